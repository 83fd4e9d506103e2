add_library(vibwalk_model STATIC
  check.cpp
  check_resolved.cpp
  describe.cpp
  diagnostics.cpp
  kinematics.cpp
  loader.cpp
  model.cpp
  resolve.cpp
  writer.cpp
  names.cpp
  xml_reader.cpp
)
target_include_directories(vibwalk_model PUBLIC "${PROJECT_SOURCE_DIR}/include"
                                          PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vibwalk_model
  PUBLIC Eigen3::Eigen vibwalk_io
  PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json vibwalk_warnings)
