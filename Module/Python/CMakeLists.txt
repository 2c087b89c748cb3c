# The peelaway Python package: the wrapped modules come from
# vtk_module_wrap_python; __init__.py gathers them under one name.
set(peelaway_package_dir "${CMAKE_BINARY_DIR}/${peelaway_python_destination}/peelaway")
set(peelaway_python_modules "")
foreach (module IN LISTS peelaway_wrapped_modules)
  get_property(library_name TARGET "${module}" PROPERTY INTERFACE_vtk_module_library_name)
  list(APPEND peelaway_python_modules "${library_name}")
endforeach ()
string(REPLACE ";" "\", \"" PEELAWAY_PYTHON_MODULES "${peelaway_python_modules}")
configure_file(peelaway/__init__.py.in "${peelaway_package_dir}/__init__.py" @ONLY)
install(FILES "${peelaway_package_dir}/__init__.py"
  DESTINATION "${peelaway_python_destination}/peelaway"
  COMPONENT python)
