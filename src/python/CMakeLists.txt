# vibwalk._core: the pybind11 extension behind `import vibwalk` (python/vibwalk/). Built
# into build/python/vibwalk/ together with the package's Python files, so that
# `PYTHONPATH=build/python` imports it from the build tree; `cmake --install` installs the
# package into VIBWALK_PYTHON_INSTALL_DIR. Debian's interpreter and pybind11 (2.10).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter, the one python3-numpy and python3-pytest belong to (a pyenv or
  # venv python3 first on PATH has neither); -DPython3_EXECUTABLE=... chooses another.
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

# NO_EXTRAS: no LTO (its link step is slow and noisy on 2 cores) and no stripping.
pybind11_add_module(vibwalk_python MODULE NO_EXTRAS
  module.cpp
  run_binding.cpp
  simulation_binding.cpp
  columns.cpp
)
set_target_properties(vibwalk_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python/vibwalk")
target_link_libraries(vibwalk_python PRIVATE vibwalk_frames vibwalk_runner vibwalk_setup
  vibwalk_core vibwalk_warnings)

# The package's Python files next to the extension (copied at configure time; CMake
# re-runs when one changes).
set(_pkg "${PROJECT_SOURCE_DIR}/python/vibwalk")
file(GLOB_RECURSE _py_files RELATIVE "${_pkg}" CONFIGURE_DEPENDS
  "${_pkg}/*.py" "${_pkg}/*.pyi" "${_pkg}/py.typed")
foreach(f IN LISTS _py_files)
  configure_file("${_pkg}/${f}" "${CMAKE_BINARY_DIR}/python/vibwalk/${f}" COPYONLY)
endforeach()

set(VIBWALK_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE PATH "Where cmake --install puts the vibwalk package (relative to the prefix)")
install(TARGETS vibwalk_python LIBRARY DESTINATION "${VIBWALK_PYTHON_INSTALL_DIR}/vibwalk")
install(DIRECTORY "${_pkg}/" DESTINATION "${VIBWALK_PYTHON_INSTALL_DIR}/vibwalk"
  FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed"
  PATTERN "__pycache__" EXCLUDE)
