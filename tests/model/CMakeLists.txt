vibwalk_add_test(test_model
  test_anthropometry.cpp
  test_female.cpp
  test_bad_input.cpp
  test_muscle_geometry.cpp
  test_roundtrip.cpp
  test_scaling.cpp
  test_structure.cpp
)
target_link_libraries(test_model PRIVATE vibwalk_model)

vibwalk_add_test(test_describe_cli test_describe_cli.cpp)
target_link_libraries(test_describe_cli PRIVATE vibwalk_model nlohmann_json::nlohmann_json)
target_compile_definitions(test_describe_cli PRIVATE VIBWALK_RUN="$<TARGET_FILE:vibwalk-run>")
add_dependencies(test_describe_cli vibwalk-run)
