# The Rendering module's files: Rendering/CMakeLists.txt builds them for VTK,
# and the ParaView plugin's module (Module/ParaView/Plugin/PeelAwayRendering)
# builds the same files for ParaView's VTK.
set(peelaway_rendering_classes
  vtkPeelCameraOrientation
  vtkPeelFeaturePlacement
  vtkPeelPicker
  vtkPeelTransferFunctionPresets
  vtkPeelVolumeMapper)
set(peelaway_rendering_private_classes
  vtkPeelContexts
  vtkPeelDirectionFold
  vtkPeelHookCheck
  vtkPeelProxyGeometry
  vtkPeelShaderInjector
  vtkPeelSteadyLights
  vtkPeelTextures)
# Private code that is not a class of its own.
set(peelaway_rendering_private_sources
  vtkPeelBlendHooks.cxx vtkPeelInputCheck.cxx vtkPeelUniformUpload.cxx)
set(peelaway_rendering_private_headers
  vtkPeelBlendHooks.h vtkPeelInputCheck.h vtkPeelUniformUpload.h)
# GLSL lives in real files, one per concern, embedded as C strings.
set(peelaway_rendering_shader_files
  glsl/vtkPeelDeclarations.glsl
  glsl/vtkPeelRayInit.glsl
  glsl/vtkPeelRayLoop.glsl
  glsl/vtkPeelSampling.glsl
  glsl/vtkPeelShading.glsl)
