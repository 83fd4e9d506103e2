# pytest for the Python module (python/vibwalk), one ctest entry per file so that ctest -j
# runs them side by side. Debian's interpreter and python3-pytest (scripts/setup.sh).
if(NOT TARGET vibwalk_python)
  return()
endif()
file(GLOB _py_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(t IN LISTS _py_tests)
  get_filename_component(_name "${t}" NAME_WE)
  add_test(NAME python.${_name}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${t}"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(python.${_name} PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;VIBWALK_RUN=$<TARGET_FILE:vibwalk-run>;VIBWALK_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()
