# GLSL lives in real files, one per concern, embedded as C strings.
set(shader_files
  glsl/vtkPeelDeclarations.glsl
  glsl/vtkPeelRayInit.glsl
  glsl/vtkPeelRayLoop.glsl
  glsl/vtkPeelSampling.glsl
  glsl/vtkPeelShading.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(PeelAway::Rendering
  CLASSES
    vtkPeelCameraOrientation
    vtkPeelFeaturePlacement
    vtkPeelPicker
    vtkPeelTransferFunctionPresets
    vtkPeelVolumeMapper
  PRIVATE_CLASSES
    vtkPeelContexts
    vtkPeelHookCheck
    vtkPeelProxyGeometry
    vtkPeelShaderInjector
    vtkPeelSteadyLights
    vtkPeelTextures
  SOURCES ${shader_sources} vtkPeelInputCheck.cxx vtkPeelUniformUpload.cxx
  PRIVATE_HEADERS ${shader_headers} vtkPeelInputCheck.h vtkPeelUniformUpload.h)
