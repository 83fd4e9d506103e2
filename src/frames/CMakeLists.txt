# vibwalk_frames: the runner's frames (snapshots, video) drawn off-screen through OSMesa,
# for vibwalk-run and the Python module. The glue between the runner's FrameRenderer
# interface (no GL) and the renderer.
add_library(vibwalk_frames STATIC offscreen_frames.cpp)
target_include_directories(vibwalk_frames PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(vibwalk_frames PUBLIC vibwalk_runner vibwalk_render_offscreen
  PRIVATE vibwalk_warnings)
