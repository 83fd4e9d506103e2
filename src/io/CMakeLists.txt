# vibwalk_io: reading input files and writing output files safely (POSIX only, no deps).
add_library(vibwalk_io STATIC
  input_file.cpp
  part_file.cpp
  program_path.cpp
)
target_include_directories(vibwalk_io PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(vibwalk_io PRIVATE vibwalk_warnings)
