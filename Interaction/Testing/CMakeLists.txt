add_subdirectory(Cxx)
if (PEELAWAY_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
