vibwalk_add_test(sim_tests
  test_platform_motion.cpp
  test_platform_ramp.cpp
  test_platform_contact.cpp
  test_determinism.cpp
  test_channels.cpp
  test_full_model.cpp
  test_guard_and_actuators.cpp
  test_sparse_rows.cpp
  test_motor_noise.cpp
  test_generalized_forces.cpp
)
target_include_directories(sim_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../physics")
target_link_libraries(sim_tests PRIVATE vibwalk_sim vibwalk_physics vibwalk_model)
