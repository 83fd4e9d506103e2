// The step pipeline (DESIGN "One step"): the simulation owns its substep loop of fixed
// length h and, per substep, moves the platform, runs the actuators, adds the passive joint
// moments, steps Bullet once, reads the state back and checks it. See docs/physics.md.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vibwalk/model/kinematics.hpp"
#include "vibwalk/model/model.hpp"
#include "vibwalk/physics/body_state.hpp"
#include "vibwalk/physics/physics_world.hpp"
#include "vibwalk/sim/actuator.hpp"
#include "vibwalk/sim/divergence_guard.hpp"
#include "vibwalk/sim/generalized_forces.hpp"
#include "vibwalk/sim/platform_motion.hpp"

namespace vibwalk {

struct SimulationOptions {
  double substep = 0;           ///< [s]; <= 0: Model::simulation.substep
  bool root_held = false;       ///< PhysicsOptions::root_held
  int held_segment = 0;         ///< with root_held: the segment held in space (0: the root)
  bool sagittal_plane = false;  ///< PhysicsOptions::sagittal_plane (test.sagittal_plane)
  /// PhysicsOptions::sagittal_max_force [N], sagittal_max_torque [N m]
  double sagittal_max_force = std::numeric_limits<double>::infinity();
  double sagittal_max_torque = std::numeric_limits<double>::infinity();
  std::optional<bool> leg_self_collision;  ///< unset: Model::simulation.leg_self_collision
  PlatformMotion platform_motion;          ///< default: still
  bool build_platform = true;              ///< false: no platform box (hanging tests)
  JointAngles initial_angles;              ///< [rad]; empty: all zero
  JointAngles initial_rates;               ///< [rad/s], like initial_angles; empty: all zero
  /// The root segment's initial COM velocity [m/s], world frame (a held root ignores it).
  Eigen::Vector3d initial_root_velocity = Eigen::Vector3d::Zero();
  GuardBounds guard;
  int solver_iterations = 50;            ///< PhysicsOptions::solver_iterations
  double solver_residual_threshold = 0;  ///< PhysicsOptions::solver_residual_threshold
  bool sparse_rows = true;               ///< PhysicsOptions::sparse_rows
  bool deferred_body_update = true;      ///< PhysicsOptions::deferred_body_update
  bool factored_contacts = true;         ///< PhysicsOptions::factored_contacts
  bool factored_limits = true;           ///< PhysicsOptions::factored_limits
  bool row_space = true;                 ///< PhysicsOptions::row_space
  bool factored_dynamics = true;         ///< PhysicsOptions::factored_dynamics
  /// The passive joint moments' mobility (PhysicsWorld::coordinate_mobility, 34 of
  /// Bullet's O(n) solves) is recomputed once every this many substeps and reused in
  /// between (1: every substep). It follows the pose, which moves little in a few ms, and
  /// enters only the small passive damping's implicit factor. Controllers that ask for the
  /// mobility get it fresh. docs/performance.md measures it.
  int mobility_interval = 1;
};

class Simulation {
 public:
  /// Builds the body and places it in the standing pose for the initial angles: the
  /// lowest point of the body on the platform top (y = 0), root at x = z = 0.
  explicit Simulation(const Model& model, SimulationOptions options = {});
  /// The same on a shared read-only model (a RunSetup's): no copy is made.
  explicit Simulation(std::shared_ptr<const Model> model, SimulationOptions options = {});
  ~Simulation();

  /// Not owned; called in the order added. Keep them alive as long as the simulation.
  void add_actuator(Actuator* actuator);

  /// One substep. Returns false (and changes nothing) once the guard has stopped the run.
  bool step();
  /// Steps until time() >= t - h/2. Returns false if the guard stopped the run.
  bool run_until(double t);
  /// Back to time 0, the initial pose at rest, actuators reset, the guard cleared.
  void reset();
  /// The platform follows `motion` (at the absolute time) from the next substep on: a
  /// change applies from the current time, without a restart (the window's panel). A
  /// motion whose displacement differs from the current one moves the platform in one
  /// substep.
  void set_platform_motion(PlatformMotion motion) { options_.platform_motion = std::move(motion); }

  double time() const { return state_.time; }
  double substep() const { return h_; }
  long steps() const { return steps_; }
  /// The last good state (never holds NaN).
  const BodyState& state() const { return state_; }
  bool stopped() const { return !stop_message_.empty(); }
  /// "t = 1.234 s: joint knee_l.flex: ..." when the guard stopped the run.
  const std::string& stop_message() const { return stop_message_; }

  const Model& model() const { return *model_; }
  const std::shared_ptr<const Model>& model_ptr() const { return model_; }
  const SimulationOptions& options() const { return options_; }
  PhysicsWorld& physics() { return *physics_; }

 private:
  void place_initial();

  std::shared_ptr<const Model> model_;
  SimulationOptions options_;
  JointSubtrees subtrees_;
  double h_ = 1e-3;
  std::unique_ptr<PhysicsWorld> physics_;
  std::vector<Actuator*> actuators_;
  BodyState state_, next_;
  BodyCommands commands_;
  BodyCommands control_, scratch_;  ///< the controllers' loads (torque.control); one's own
  std::vector<std::vector<double>> mobility_;
  /// per joint, per coordinate [N m]: this step's loads, kept so the step allocates nothing
  std::vector<std::vector<double>> actuator_torques_, control_torques_, passive_;
  long steps_ = 0;
  std::string stop_message_;
};

}  // namespace vibwalk
