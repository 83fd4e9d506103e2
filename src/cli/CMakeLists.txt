# vibwalk-run: the headless runner. Off-screen frames through OSMesa (never libGL).
add_executable(vibwalk-run main.cpp snapshot_model.cpp run_command.cpp list_keys.cpp)
target_include_directories(vibwalk-run PRIVATE "${PROJECT_SOURCE_DIR}/src/model")
target_link_libraries(vibwalk-run PRIVATE vibwalk_frames vibwalk_runner vibwalk_core vibwalk_render_offscreen
  tinyxml2::tinyxml2 vibwalk_warnings)
