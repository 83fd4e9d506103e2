vibwalk_add_test(runner_tests test_run.cpp test_run_fall.cpp test_output_dir.cpp test_frontal_muscles.cpp
  test_rescaled_standing.cpp test_walking_metabolic.cpp test_walking_planar.cpp
  test_walking_fall_steps.cpp)

vibwalk_add_test(runner_speed_tests test_speed_settings.cpp)
target_link_libraries(runner_speed_tests PRIVATE vibwalk_runner nlohmann_json::nlohmann_json)
target_link_libraries(runner_tests PRIVATE vibwalk_runner nlohmann_json::nlohmann_json)

vibwalk_add_test(runner_cli_tests test_run_cli.cpp test_robust_cli.cpp test_cli_keys_units.cpp)
target_link_libraries(runner_cli_tests PRIVATE vibwalk_runner nlohmann_json::nlohmann_json)
target_compile_definitions(runner_cli_tests PRIVATE VIBWALK_RUN="$<TARGET_FILE:vibwalk-run>")
add_dependencies(runner_cli_tests vibwalk-run)

vibwalk_add_test(runner_thesis_tests test_thesis_scenarios.cpp)
target_link_libraries(runner_thesis_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(runner_thesis_tests PRIVATE VIBWALK_RUN="$<TARGET_FILE:vibwalk-run>")
add_dependencies(runner_thesis_tests vibwalk-run)

# plots.png through gnuplot (issue 19): the script alone, and the page of a short default run.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
vibwalk_add_test(runner_plot_tests test_plots.cpp)
target_link_libraries(runner_plot_tests PRIVATE vibwalk_runner nlohmann_json::nlohmann_json
  PkgConfig::STB)
target_compile_definitions(runner_plot_tests PRIVATE VIBWALK_RUN="$<TARGET_FILE:vibwalk-run>")
add_dependencies(runner_plot_tests vibwalk-run)

# --camera and the frames' stamp (issue 19): the PNGs are read back (vibwalk_render has no GL).
vibwalk_add_test(runner_camera_tests test_cli_camera.cpp)
target_link_libraries(runner_camera_tests PRIVATE vibwalk_render)
target_compile_definitions(runner_camera_tests PRIVATE VIBWALK_RUN="$<TARGET_FILE:vibwalk-run>")
add_dependencies(runner_camera_tests vibwalk-run)
