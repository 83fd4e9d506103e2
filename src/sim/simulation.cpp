#include "vibwalk/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "vibwalk/sim/generalized_forces.hpp"
#include "vibwalk/sim/passive_moments.hpp"

namespace vibwalk {

namespace {

PhysicsOptions physics_options(const Model& model, const SimulationOptions& o) {
  PhysicsOptions p;
  p.root_held = o.root_held;
  p.held_segment = o.held_segment;
  p.sagittal_plane = o.sagittal_plane;
  p.sagittal_max_force = o.sagittal_max_force;
  p.sagittal_max_torque = o.sagittal_max_torque;
  p.leg_self_collision = o.leg_self_collision.value_or(model.simulation.leg_self_collision);
  p.gravity = model.simulation.gravity;
  p.solver_iterations = o.solver_iterations;
  p.solver_residual_threshold = o.solver_residual_threshold;
  p.sparse_rows = o.sparse_rows;
  p.deferred_body_update = o.deferred_body_update;
  p.factored_contacts = o.factored_contacts;
  p.factored_limits = o.factored_limits;
  p.row_space = o.row_space;
  p.factored_dynamics = o.factored_dynamics;
  p.build_platform = o.build_platform;
  p.contact_stiffness = model.platform.contact_stiffness;
  p.contact_damping = model.platform.contact_damping;
  return p;
}

// Adds `from`'s loads to `to` (forces and torques appended in order, joint torques summed).
void append_commands(const BodyCommands& from, BodyCommands& to) {
  to.forces.insert(to.forces.end(), from.forces.begin(), from.forces.end());
  to.torques.insert(to.torques.end(), from.torques.begin(), from.torques.end());
  for (size_t j = 0; j < from.joint_torques.size(); ++j)
    for (size_t i = 0; i < from.joint_torques[j].size(); ++i)
      to.joint_torques[j][i] += from.joint_torques[j][i];
}

}  // namespace

Simulation::Simulation(const Model& model, SimulationOptions options)
    : Simulation(std::make_shared<const Model>(model), std::move(options)) {}

Simulation::Simulation(std::shared_ptr<const Model> model, SimulationOptions options)
    : model_(std::move(model)), options_(std::move(options)), subtrees_(*model_) {
  h_ = options_.substep > 0 ? options_.substep : model_->simulation.substep;
  physics_ = std::make_unique<PhysicsWorld>(*model_, physics_options(*model_, options_));
  place_initial();
}

Simulation::~Simulation() = default;

void Simulation::add_actuator(Actuator* actuator) {
  actuators_.push_back(actuator);
}

void Simulation::place_initial() {
  JointAngles q = options_.initial_angles;
  if (q.empty()) q = zero_angles(*model_);
  const std::vector<SegmentPose> pose = standing_pose(*model_, q);
  physics_->set_pose(pose, q);
  // The start state's velocities: the root's, then the joints' on top (zero by default:
  // a body at rest, as before these options).
  if (!options_.initial_root_velocity.isZero(0))
    physics_->set_root_velocity(options_.initial_root_velocity, Eigen::Vector3d::Zero());
  if (!options_.initial_rates.empty()) physics_->set_joint_rates(q, options_.initial_rates);
  const PlatformState p0 = options_.platform_motion.at(0.0);
  physics_->teleport_platform(p0);
  state_ = BodyState::zeros(*model_);
  physics_->read_state(h_, state_);
  state_.time = 0;
  state_.platform = p0;
  next_ = state_;
  commands_.reset(*model_);
  steps_ = 0;
  mobility_.clear();  // recomputed for the new pose
  stop_message_.clear();
}

void Simulation::reset() {
  for (Actuator* a : actuators_) a->reset();
  place_initial();
}

bool Simulation::step() {
  if (stopped()) return false;
  const double t = state_.time;
  const double t1 = static_cast<double>(steps_ + 1) * h_;  // no drift from summing h
  // 1. platform at t + h
  const PlatformState p1 = options_.platform_motion.at(t1);
  physics_->set_platform(p1);
  // 2.-3. actuators (controllers, muscles)
  commands_.reset(*model_);
  control_.reset(*model_);
  for (Actuator* a : actuators_) {
    if (!a->is_controller()) {
      a->apply(t, h_, state_, commands_);
      continue;
    }
    // A controller's loads go to the body as before and are also kept apart (torque.control).
    scratch_.reset(*model_);
    a->apply(t, h_, state_, scratch_);
    append_commands(scratch_, commands_);
    append_commands(scratch_, control_);
  }
  std::vector<std::vector<double>>& actuator_torques = actuator_torques_;
  std::vector<std::vector<double>>& control_torques = control_torques_;
  generalized_forces(*model_, subtrees_, state_, commands_, actuator_torques);
  generalized_forces(*model_, subtrees_, state_, control_, control_torques);
  // 4. passive joint moments
  if (mobility_.empty() || steps_ % std::max(1, options_.mobility_interval) == 0)
    physics_->coordinate_mobility(state_, mobility_);
  std::vector<std::vector<double>>& passive = passive_;
  passive_moments(*model_, state_, h_, mobility_, passive);
  for (size_t j = 0; j < passive.size(); ++j)
    for (size_t i = 0; i < passive[j].size(); ++i) commands_.joint_torques[j][i] += passive[j][i];
  // 5. one Bullet step
  physics_->apply(commands_, state_);
  physics_->step(h_);
  // 6. read back, derived quantities, guard
  physics_->read_state(h_, next_);
  next_.time = t1;
  next_.platform = p1;
  for (size_t s = 0; s < next_.segments.size(); ++s) {
    next_.segments[s].a_W = (next_.segments[s].v_W - state_.segments[s].v_W) / h_;
    next_.segments[s].alpha_W = (next_.segments[s].w_W - state_.segments[s].w_W) / h_;
  }
  for (size_t j = 0; j < next_.joints.size(); ++j)
    for (size_t i = 0; i < next_.joints[j].size(); ++i) {
      next_.joints[j][i].torque_passive = passive[j][i];
      next_.joints[j][i].torque_actuator = actuator_torques[j][i];
      next_.joints[j][i].torque_control = control_torques[j][i];
    }
  const std::string problem = check_state(*model_, next_, options_.guard);
  if (!problem.empty()) {
    std::ostringstream msg;
    msg << "t = " << t1 << " s: " << problem;
    stop_message_ = msg.str();
    return false;
  }
  std::swap(state_, next_);
  ++steps_;
  return true;
}

bool Simulation::run_until(double t) {
  while (state_.time < t - 0.5 * h_)
    if (!step()) return false;
  return !stopped();
}

}  // namespace vibwalk
