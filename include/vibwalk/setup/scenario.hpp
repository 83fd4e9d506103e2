// A scenario file: which model, for how long, with which solver, root mode, initial pose,
// muscle excitations, platform motion, recorded channels and snapshots.
// See docs/scenario-format.md.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/model.hpp"
#include "vibwalk/sim/control/pd_posture.hpp"
#include "vibwalk/sim/control/reflex.hpp"
#include "vibwalk/sim/control/walking_reflex.hpp"
#include "vibwalk/sim/divergence_guard.hpp"
#include "vibwalk/sim/excitation.hpp"
#include "vibwalk/sim/platform_motion.hpp"

namespace vibwalk::setup {

/// A line-tagged request of the scenario file that names something in the model.
struct ExcitationEntry {
  std::string muscle;  ///< name or glob pattern ("VAS_*", "*")
  ExcitationSchedule schedule;
  /// kind csv: the file's columns (names[0] is time); the muscle's column is picked by
  /// resolve_against_model (the schedule's `column`, or the muscle's name).
  std::vector<std::string> csv_names;
  std::vector<std::vector<double>> csv_columns;
  int line = 0;
};

struct InitialAngle {
  std::string coordinate;  ///< "joint.coord", e.g. "shoulder_l.abd"
  double deg = 0;          ///< [deg]
  int line = 0;
};

/// A model value set by the scenario (<set key value/>), same keys as --set.
struct ScenarioSet {
  std::string key, value;
  int line = 0;
};

/// A <gain> of the <controller>: PD gains for every joint of a kind, one joint or one
/// coordinate (names checked against the model by resolve_against_model).
enum class GainScope { kind, joint, coordinate };
struct GainEntry {
  GainScope scope = GainScope::kind;
  std::string name;  ///< "hip", "hip_l" or "hip_l.abd"
  PdGains gains;     ///< kp [N m/rad], kd [N m s/rad]
  int line = 0;
};

/// Where the PD law's inverse effective inertias come from (docs/posture-control.md).
enum class MobilitySource { model, simulation };

/// One settable field of the reflex controller (docs/scenario-format.md, kind reflex):
/// `key` as in the file and --set ("SOL.force_gain", "lean.kp", "sol_ta_gain", ...).
struct ReflexField {
  std::string key;
  std::string unit;
  bool start_allowed = false;  ///< "start" (NaN: the first state's value) is accepted
  double* (*get)(ReflexParams&, const std::string& type);  ///< the field; type for muscles
};
/// The reflex fields: the muscle fields (key "<TYPE>.<field>") then the global ones.
const std::vector<ReflexField>& reflex_muscle_fields();
const std::vector<ReflexField>& reflex_global_fields();

/// The scenario's reflex values over reflex_default_params(): by key, NaN for "start".
struct ReflexSpec {
  std::map<std::string, double> values;
  std::map<std::string, int> lines;  ///< the line of each key's element (0: --set)
  std::string lean_segment;          ///< "" keeps the default (sacrum)
  int lean_line = 0;
};

/// The posture controller and every gain it uses (docs/scenario-format.md, <controller>).
/// `pd` starts as pd_default_params() with the tone off; the file's <gain>, <target>,
/// <balance> and attributes overwrite it.
struct ControllerSpec {
  PdPostureParams pd;
  MobilitySource mobility = MobilitySource::model;
  double kp_scale = 1;                ///< multiplies every PD kp and the balance kp_x, kp_z [-]
  double kd_scale = 1;                ///< multiplies every PD kd and the balance kd_x, kd_z [-]
  std::vector<GainEntry> gains;       ///< as written (also applied to `pd`)
  std::vector<InitialAngle> targets;  ///< <target coordinate deg>: over the initial pose
  int balance_line = 0;
  ReflexSpec reflex;  ///< kind reflex: the muscle reflexes (the PD part is `pd`)
  /// kind walking: the walking law (controller.walking.<name>) and the PD delay [s].
  WalkingReflexParams walking = walking_reflex_default_params();
  double walking_pd_delay = 0.005;
  ControllerSpec();
};

/// The PdPostureParams a run uses: spec.pd with the scales applied, the targets = the
/// resolved initial pose, then the <target> elements, and the tone off (the scenario's
/// excitations drive the muscles).
PdPostureParams controller_pd_params(
    const ControllerSpec& spec, const std::vector<std::pair<std::string, double>>& initial_deg);
/// The built-in coordinate gains (pd_default_params: the hips' and ankles' frontal and
/// rotation coordinates) for coordinates the model does not have (a hinge ankle) taken out of
/// p; one the scenario names in a <gain coordinate=...> stays (the controller reports it).
void drop_absent_builtin_gains(PdPostureParams& p, const ControllerSpec& spec, const Model& m);
/// kind reflex: reflex_default_params(the model has HAB muscles) with the scenario's
/// values, and its PD part = controller_pd_params() with the reflex's exclude list (the
/// sagittal leg coordinates, plus hip abd with HAB/HAD) and no sagittal ankle balance.
ReflexParams controller_reflex_params(
    const ControllerSpec& spec, const Model& model,
    const std::vector<std::pair<std::string, double>>& initial_deg);
/// "SOL" for "SOL_L"; the muscle types of a model, in order of appearance.
std::vector<std::string> reflex_muscle_types(const Model& model);
/// kind walking: the spec's walking law and PD delay, and its PD part = controller_pd_params()
/// (WalkingController adds the muscled coordinates to its exclude list).
WalkingControllerParams controller_walking_params(
    const ControllerSpec& spec, const std::vector<std::pair<std::string, double>>& initial_deg);
/// Sets one reflex key ("SOL.force_gain", "lean.kp", ...) from text: "" or the problem.
std::string set_reflex_value(ReflexSpec& spec, const std::string& key, const std::string& text,
                             int line = 0);
const char* to_string(GainScope s);
const char* to_string(PdLaw law);
std::optional<PdLaw> pd_law_from_string(const std::string& s);

/// none: no platform at all (the thesis' hanging-leg experiments).
enum class PlatformKind { still, sine, sines, csv, none };
const char* to_string(PlatformKind k);

struct PlatformSpec {
  PlatformKind kind = PlatformKind::still;
  Sine sine;                ///< kind sine (amplitude [m])
  std::vector<Sine> sines;  ///< kind sines
  std::string file;         ///< kind csv (resolved path)
  std::vector<Sine> roll;   ///< roll about +X (amplitudes [deg])
  double ramp = 0;          ///< [s] fade-in of the whole motion (PlatformMotion::with_ramp)
  int line = 0;
};

struct RecordSpec {
  double rate = 100;                       ///< [Hz]
  std::vector<std::string> channels{"*"};  ///< glob patterns of recorded channels
  std::vector<std::string> exclude;        ///< glob patterns left out
  int line = 0;
};

/// The fall criterion and what a fall does (issue 18; --set keys fall.*; the test itself is
/// measures::check_fall, docs/posture-control.md "Measures").
struct FallSpec {
  bool stop = true;                  ///< a fall ends the run (exit 4, end "fell")
  double com_ratio = 0.7;            ///< fallen: COM below this fraction of its standing height
  double contact_tolerance = 0.002;  ///< [m] a non-foot segment this close to the top touches
  double com_outside = -1;           ///< [m] COM this far outside the base of support; < 0: off
  /// the measures' standing part: COM above this fraction of its standing height (and the
  /// XcoM inside the base of support)
  double standing_com_ratio = 0.9;
};

struct Scenario {
  std::string name;
  std::string path;        ///< the scenario file
  std::string model_file;  ///< resolved (relative to the scenario file's folder)
  int model_line = 0;
  double duration = 1.0;             ///< [s]
  std::optional<double> substep;     ///< [s]; unset: the model's
  std::optional<SolverKind> solver;  ///< unset: each muscle's own (the model's)
  std::optional<ActivationIntegrator> activation_integrator;  ///< unset: the model's
  /// Bullet's solver (keys simulation.solver_iterations, simulation.solver_residual_threshold;
  /// SimulationOptions); unset: SimulationOptions' defaults.
  std::optional<int> solver_iterations;
  std::optional<double> solver_residual_threshold;
  std::optional<int> mobility_interval;  ///< key simulation.mobility_interval
  /// key simulation.factored_contacts (PhysicsOptions::factored_contacts)
  bool factored_contacts = true;
  /// key simulation.factored_limits (PhysicsOptions::factored_limits)
  bool factored_limits = true;
  /// key simulation.row_space (PhysicsOptions::row_space)
  bool row_space = true;
  /// key simulation.factored_dynamics (PhysicsOptions::factored_dynamics)
  bool factored_dynamics = true;
  /// Posture controller: "none", "pd_posture" (PdPostureController with `control.pd`,
  /// targets = the initial pose, tone left to the excitations) or "reflex"
  /// (ReflexController with controller_reflex_params()).
  std::string controller = "none";
  int controller_line = 0;
  ControllerSpec control;
  bool root_held = false;    ///< true: the root segment is held in space
  std::string held_segment;  ///< as written ("" when free)
  int root_line = 0;
  /// Key test.sagittal_plane: the (free) root held in the sagittal plane, a test option
  /// (PhysicsOptions::sagittal_plane; docs/walking.md).
  bool sagittal_plane = false;
  /// Keys test.sagittal_plane.max_force [N] and .max_torque [N m]: the hold's bounds (an
  /// assist that gives way beyond them); infinity (the default): the rigid hold.
  double sagittal_max_force = std::numeric_limits<double>::infinity();
  double sagittal_max_torque = std::numeric_limits<double>::infinity();
  std::vector<InitialAngle> initial;
  /// The start state's velocities (keys initial_rate.<JOINT>.<COORD> [deg/s] and
  /// initial.root.vx|vy|vz [m/s], world frame); unset: at rest.
  std::vector<std::pair<std::string, double>> initial_rate_deg_s;
  std::array<double, 3> initial_root_velocity{{0, 0, 0}};
  /// Motor noise (keys noise.excitation [-], noise.seed; MuscleSetOptions).
  double noise_excitation = 0;
  double noise_seed = 0;          ///< a whole number in [0, 2^53]
  double default_excitation = 0;  ///< [-] muscles no <excitation> names
  std::vector<ExcitationEntry> excitations;
  PlatformSpec platform;
  RecordSpec record;
  std::vector<double> snapshots;  ///< [s]
  int snapshots_line = 0;
  GuardBounds guard;
  FallSpec fall;
  std::vector<ScenarioSet> sets;
  int simulation_line = 0;

  // --- filled by resolve_against_model ---
  std::vector<ExcitationSchedule> muscle_schedules;         ///< indexed like Model::muscles
  std::vector<std::pair<std::string, double>> initial_deg;  ///< merged "joint.coord" -> deg
};

/// Reads and checks a scenario file (names in the model are checked later). Every problem
/// is added to `diag` as `path:line: error: ...`.
std::optional<Scenario> load_scenario(const std::string& path, Diagnostics& diag);
std::optional<Scenario> load_scenario_from_string(const std::string& xml, const std::string& path,
                                                  Diagnostics& diag);

/// Checks the scenario's names against the model (muscles, joint coordinates, the held
/// segment) and fills muscle_schedules and initial_deg. Errors at the scenario's lines.
bool resolve_against_model(Scenario& scenario, const Model& model, Diagnostics& diag);

/// The platform motion the scenario describes (reads the CSV of kind csv). On a problem
/// returns nothing and sets `error` ("path:line: error: ...").
std::optional<PlatformMotion> make_platform_motion(const PlatformSpec& spec, std::string* error);

}  // namespace vibwalk::setup
