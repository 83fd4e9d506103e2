vibwalk_add_test(io_tests
  test_input_file.cpp
  test_part_file.cpp
  test_program_path.cpp
)
target_link_libraries(io_tests PRIVATE vibwalk_io vibwalk_model)
