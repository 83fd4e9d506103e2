// The subject model: what the XML file says (ModelSpec) and the resolved, scaled values
// every other layer reads (Model). Immutable after loading. No Bullet, no GL.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vibwalk {

enum class JointType { hinge, double_hinge, ball, fixed };
enum class PathKind { points, joint_angle };
enum class SolverKind { newton_raphson, velocity_integration };
enum class ActivationIntegrator { exact, forward_euler };
enum class ShapeKind { capsule, sphere };

const char* to_string(JointType t);
const char* to_string(PathKind k);
const char* to_string(SolverKind s);
const char* to_string(ActivationIntegrator a);
const char* to_string(ShapeKind s);
std::optional<JointType> joint_type_from_string(const std::string& s);
std::optional<SolverKind> solver_from_string(const std::string& s);
std::optional<ActivationIntegrator> integrator_from_string(const std::string& s);

/// One rigid segment. Frame: origin at the centre of mass, axes parallel to the world
/// axes in the neutral standing pose (+Y up, +X forward, +Z to the subject's right).
struct Segment {
  std::string name;
  // --- as written in the file (reference subject, before scaling) ---
  double length_ref = 0;         ///< [m] joint centre to joint centre (or sphere diameter)
  double mass_fraction = 0;      ///< [-] of the subject's mass
  double com_fraction = 0.5;     ///< [-] centre of mass along `axis`, from the proximal end
  bool com_from_distal = false;  ///< true: com_fraction is measured from the distal end
  Eigen::Vector3d gyration = Eigen::Vector3d::Zero();  ///< [-] radii about x,y,z / length
  double radius_ref = 0;                               ///< [m] capsule (or sphere) radius
  Eigen::Vector3d axis = -Eigen::Vector3d::UnitY();    ///< proximal -> distal, unit
  ShapeKind shape = ShapeKind::capsule;
  // --- resolved (scaled) ---
  double length = 0;  ///< [m]
  double mass = 0;    ///< [kg]
  double radius = 0;  ///< [m]
  double com = 0.5;   ///< [-] resolved: centre of mass from the proximal end
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  ///< [kg m^2] principal, about the COM
  /// Proximal and distal ends relative to the COM, in the segment frame [m] (a sphere's
  /// centre for both).
  Eigen::Vector3d proximal() const {
    return shape == ShapeKind::sphere ? Eigen::Vector3d::Zero()
                                      : Eigen::Vector3d(-com * length * axis);
  }
  Eigen::Vector3d distal() const {
    return shape == ShapeKind::sphere ? Eigen::Vector3d::Zero()
                                      : Eigen::Vector3d((1.0 - com) * length * axis);
  }
  int line = 0;  ///< line in the model file (0 if built in code)
};

/// Limits, passive moments and names of one joint coordinate.
struct JointCoordinate {
  std::string name;                    ///< "flex", "abd" or "rot"
  Eigen::Vector3d axis;                ///< unit axis in the parent frame (neutral pose)
  double lo_deg = -180, hi_deg = 180;  ///< [deg] limits
  double rest_deg = 0;                 ///< [deg] rest angle of the passive spring
};

struct Joint {
  std::string name;  ///< e.g. "hip_l"
  std::string kind;  ///< one of the 15 kinds, e.g. "hip"
  JointType type = JointType::fixed;
  bool locked = false;  ///< built as a fixed joint; keeps its place, adds no DOF
  std::string parent, child;
  int parent_index = -1, child_index = -1;
  // --- as written (reference subject) ---
  Eigen::Vector3d position_ref = Eigen::Vector3d::Zero();        ///< [m] in parent, from its COM
  Eigen::Vector3d child_position_ref = Eigen::Vector3d::Zero();  ///< [m] in child, from its COM
  bool position_given = false;                                   ///< false: the parent's distal end
  bool child_position_given = false;  ///< false: the child's proximal end
  // --- resolved ---
  Eigen::Vector3d position = Eigen::Vector3d::Zero();        ///< [m] pivot in parent frame
  Eigen::Vector3d child_position = Eigen::Vector3d::Zero();  ///< [m] pivot in child frame
  /// Coordinates in order: hinge {flex}, double_hinge {flex, abd}, ball {flex, abd, rot},
  /// fixed {}. A locked joint still lists its coordinates (their limits are unused).
  std::vector<JointCoordinate> coords;
  double stiffness = 0;  ///< [N m/rad] passive spring toward the rest angles
  double damping = 0;    ///< [N m s/rad] passive damper
  int dof() const { return locked ? 0 : static_cast<int>(coords.size()); }
  int line = 0;
};

/// A point fixed in a segment (muscle origin, via point or insertion).
struct PathPoint {
  std::string segment;
  int segment_index = -1;
  Eigen::Vector3d at_ref = Eigen::Vector3d::Zero();  ///< [m] from the segment COM, as written
  Eigen::Vector3d at = Eigen::Vector3d::Zero();      ///< [m] resolved (scaled)
  int line = 0;
};

/// One crossed joint of a joint-angle path (thesis Table 13, Geyer & Herr 2010).
/// Geyer's angle phi = offset_deg + direction * q_deg, q the joint coordinate.
struct CrossedJoint {
  std::string joint;
  int joint_index = -1;
  std::string coordinate = "flex";
  int coord_index = 0;
  bool hip_like = false;   ///< true: constant arm r (hip); false: r cos(phi - phi_max)
  double r_ref = 0;        ///< [m] moment arm, as written
  double r = 0;            ///< [m] resolved (scaled)
  double phi_max_deg = 0;  ///< [deg] angle of the maximum arm (knee, ankle)
  double phi_ref_deg = 0;  ///< [deg] angle at which l_MTU = l_opt + l_slack
  double rho = 1;          ///< [-] pennation / fibre-length factor
  double sign = 1;         ///< +1: the muscle lengthens as phi grows
  double offset_deg = 0;   ///< [deg]
  double direction = 1;    ///< +1 or -1
  int line = 0;
};

struct Muscle {
  std::string name;  ///< e.g. "VAS_L"
  // --- as written ---
  double f_max_ref = 0;    ///< [N] for the reference subject
  double l_opt_ref = 0;    ///< [m]
  double v_max = 0;        ///< [l_opt/s], positive
  double l_slack_ref = 0;  ///< [m]; <= 0 in the file: "from the geometry" (see docs)
  bool l_slack_from_geometry = false;
  SolverKind solver = SolverKind::newton_raphson;
  bool solver_given = false;  ///< false: the simulation default solver
  /// The active path. A muscle may carry both kinds (`points` and `crossed` both
  /// non-empty); `path_kind` says which one acts (the file's `path` attribute).
  PathKind path_kind = PathKind::points;
  bool path_given = false;            ///< the file named the active path
  std::vector<PathPoint> points;      ///< points path: origin, via points..., insertion
  std::vector<CrossedJoint> crossed;  ///< joint-angle path: one entry per crossed joint
  int joint_angle_line = 0;
  /// Points path: the joint angles [deg] ("joint.coord", value) of the pose at which
  /// l_MTU = l_opt + l_slack (Table 13's reference angles); used when l_slack comes from
  /// the geometry. Unlisted coordinates are 0.
  std::vector<std::pair<std::string, double>> reference_deg;
  int path_line = 0;
  // --- resolved ---
  double f_max = 0, l_opt = 0, l_slack = 0;
  int line = 0;
};

/// Shared muscle constants (DESIGN.md "The muscle").
struct MuscleConstants {
  double w = 0.56;
  double c = -2.995732273553991;  ///< ln(0.05)
  double N = 1.5;
  double K = 5.0;
  double eps_ref = 0.04;
  double tau_act = 0.01;     ///< [s]
  double fl_exponent = 3.0;  ///< Geyer & Herr 2010: 3; the thesis: 4
  double a_min = 0.01;
  double neural_delay = 0.0;  ///< [s] excitation -> activation delay
  ActivationIntegrator integrator = ActivationIntegrator::exact;
  double solver_tolerance = 1e-3;  ///< [-] force residual relative to F_max
  int solver_max_iterations = 50;
  int line = 0;
};

struct Platform {
  Eigen::Vector3d size = Eigen::Vector3d(1.2, 0.05, 1.0);  ///< [m] box x, y, z
  double friction = 1.0;                                   ///< [-]
  double restitution = 0.0;                                ///< [-]
  /// Compliant contact per contact point (docs/physics.md): [N/m], [N s/m]; 0: rigid.
  double contact_stiffness = 1e6;
  double contact_damping = 5e3;
  int line = 0;
};

struct SimulationDefaults {
  double substep = 1e-3;  ///< [s]
  SolverKind solver = SolverKind::newton_raphson;
  bool leg_self_collision = false;
  double gravity = 9.81;  ///< [m/s^2] magnitude, along -Y
  int line = 0;
};

struct Subject {
  double height = 1.741;            ///< [m] of this subject
  double mass = 73.0;               ///< [kg] of this subject
  double reference_height = 1.741;  ///< [m] of the subject the file's lengths describe
  double reference_mass = 73.0;     ///< [kg] of the subject the file's forces describe
  double scale_length = 1.0;        ///< thesis <Scale length>
  double scale_mass = 1.0;          ///< thesis <Scale mass>
  int line = 0;
  /// Factors applied to the file's values.
  double length_factor() const { return height / reference_height * scale_length; }
  double mass_total() const { return mass * scale_mass; }
  /// F_max scales with cross-section: (mass ratio)^(2/3) (geometric similarity).
  double force_factor() const;
};

struct Model {
  std::string name;
  std::string source_path;  ///< file it was loaded from ("" if built in code)
  Subject subject;
  std::vector<Segment> segments;  ///< segments[0] is the root (the tree's only parentless one)
  std::vector<Joint> joints;
  std::vector<Muscle> muscles;
  MuscleConstants constants;
  Platform platform;
  SimulationDefaults simulation;

  int segment_index(const std::string& name) const;  ///< -1 if absent
  std::vector<std::string> segment_names() const;    ///< in file order
  int joint_index(const std::string& name) const;
  int muscle_index(const std::string& name) const;
  double total_mass() const;
  int dof() const;  ///< unlocked joint DOF, not counting the root
  /// Joint whose child is segment i (-1 for the root).
  int parent_joint_of(int segment) const;
};

}  // namespace vibwalk
