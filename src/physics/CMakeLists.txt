# vibwalk_physics: the humanoid in Bullet (the only library that includes Bullet headers).
# Bullet is PRIVATE: the public headers in include/vibwalk/physics hold no Bullet types.
add_library(vibwalk_physics STATIC
  body_state.cpp
  joint_angles.cpp
  coordinate_limit.cpp
  sagittal_hold.cpp
  mass_matrix.cpp
  forward_dynamics.cpp
  factored_world.cpp
  dynamics_check.cpp
  sparse_row_solver.cpp
  contact_rows.cpp
  limit_rows.cpp
  row_space.cpp
  row_space_sweep.cpp
  body_builder.cpp
  physics_world.cpp
  state_reader.cpp
  joint_rates.cpp
)
target_include_directories(vibwalk_physics PUBLIC "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(vibwalk_physics PUBLIC vibwalk_model PRIVATE PkgConfig::BULLET vibwalk_warnings)
