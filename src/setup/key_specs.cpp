// The one table of keys (include/vibwalk/setup/key_specs.hpp). Ranges of the model's keys
// are the model file's own check (src/model/check.cpp); a test holds the two together.
#include "vibwalk/setup/key_specs.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "xml_reader.hpp"

namespace vibwalk::setup {

namespace {

using R = ValueRange;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Whole numbers that fit a counter: in [1, 10^6].
R whole_count() {
  R r = R::closed(1, 1e6);
  r.whole = true;
  return r;
}

/// Whole numbers from 0 to 2^53 (every one is exact as a double): a seed.
R whole_seed() {
  R r = R::closed(0, 9007199254740992.0);
  r.whole = true;
  return r;
}

KeySpec num(std::string pattern, std::string unit, R range, std::string def, std::string doc) {
  return {std::move(pattern), std::move(unit), range, "", std::move(def), std::move(doc), false};
}
KeySpec word(std::string pattern, std::string values, std::string def, std::string doc) {
  return {std::move(pattern), "",   R::any(), std::move(values), std::move(def),
          std::move(doc),     false};
}
KeySpec model(KeySpec k) {
  k.model_value = true;
  return k;
}

std::vector<KeySpec> make_specs() {
  const R any = R::any(), pos = R::above(0), nonneg = R::at_least(0), unit = R::closed(0, 1);
  const std::string gain_doc = "a PD gain of the posture controller's torque law";
  const std::string file = "the model file's";
  return {
      // --- the run ---
      num("duration", "s", pos, "required", "simulated time: round(duration / substep) substeps"),
      num("substep", "s", {0, 0.1, true, false}, "the model's simulation.substep",
          "fixed step of the pipeline"),
      word("solver", "newton_raphson | velocity_integration", "each muscle's own",
           "every muscle's fibre solver"),
      model(word("activation.integrator", "exact | forward_euler", file,
                 "activation update (forward_euler: the thesis' eq. 20)")),
      word("root", "free | held", "free", "held: root.segment is held in space"),
      word("root.segment", "a segment name", "the model's root",
           "the segment held in space (sets root=held)"),
      word("test.sagittal_plane", "true | false", "false",
           "test option: the free root held in the sagittal plane (no lateral move, roll, yaw)"),
      num("test.sagittal_plane.max_force", "N", nonneg, "inf (unbounded: the rigid hold)",
          "with test.sagittal_plane: bounds the hold's lateral force; bounded, it resists"
          " the motion only (no pull back to the plane)"),
      num("test.sagittal_plane.max_torque", "N m", nonneg, "inf (unbounded: the rigid hold)",
          "with test.sagittal_plane: bounds the hold's roll and yaw torques (as max_force)"),
      word("controller", "none | pd_posture | reflex | walking", "none", "the posture controller"),
      num("record.rate", "Hz", pos, "100", "recorded samples per second (plus t = 0)"),
      word("record.channels", "glob patterns", "*", "the channels recorded (time is first)"),
      word("record.exclude", "glob patterns", "(none)", "channels left out"),
      num("snapshots.times", "s", nonneg, "the scenario's",
          "PNG snapshot times, space-separated; empty: none"),
      num("platform.amplitude", "m", any, "0", "the sine's amplitude (still becomes sine)"),
      num("platform.frequency", "Hz", nonneg, "0", "the sine's frequency"),
      num("platform.phase", "deg", any, "0", "the sine's phase"),
      word("platform.motion", "still | sine | sines | csv | none", "still",
           "the platform's mediolateral motion"),
      word("platform.file", "a CSV file time,z [s, m]", "(none)",
           "motion csv from this file (sets platform.motion=csv)"),
      // 0 by default: a scenario without the key moves as before.
      num("platform.ramp", "s", nonneg, "0",
          "fade the motion in over this time (quintic: no step in position, velocity or "
          "acceleration)"),
      num("platform.roll.amplitude", "deg", any, "0", "roll about +X: one sine's amplitude"),
      num("platform.roll.frequency", "Hz", nonneg, "0", "the roll sine's frequency"),
      num("platform.roll.phase", "deg", any, "0", "the roll sine's phase"),
      num("simulation.solver_iterations", "-", whole_count(), "50",
          "Bullet's constraint solver iterations per substep (docs/performance.md)"),
      num("simulation.solver_residual_threshold", "N^2 s^2", nonneg, "0",
          "the solver's early exit on its residual (0: none)"),
      num("simulation.mobility_interval", "-", whole_count(), "1",
          "substeps between the passive moments' mobility updates"),
      word("simulation.factored_contacts", "true | false", "true",
           "contact rows' responses from the mass matrix's factor; false: Bullet's own "
           "(docs/performance.md)"),
      word("simulation.factored_limits", "true | false", "true",
           "with factored_contacts, the revolute joint limits' rows too; false: Bullet's own "
           "(docs/performance.md)"),
      word("simulation.row_space", "true | false", "true",
           "the solver's iterations on the rows' Delassus matrix; false: on the body's "
           "velocity change, Bullet's numbers (docs/performance.md)"),
      word("simulation.factored_dynamics", "true | false", "true",
           "the body's forward dynamics from the mass matrix's factor; false: Bullet's "
           "articulated-body pass (docs/performance.md)"),
      num("guard.max_speed", "m/s", pos, "50", "divergence guard: a segment's speed"),
      num("guard.max_angular_speed", "rad/s", pos, "500",
          "divergence guard: a segment's angular speed"),
      num("guard.max_limit_excess", "deg", pos, "20", "divergence guard: a joint beyond its limit"),
      word("fall.stop", "true | false", "true",
           "a fall ends the run (exit 4, end fell); false: it goes on, the measures stop"),
      num("fall.com_ratio", "-", {0, 1, true, true}, "0.7",
          "fallen: COM height above the platform below this fraction of its first sample's"),
      num("fall.contact_tolerance", "m", nonneg, "0.002",
          "fallen: a segment other than the feet this close to the platform top"),
      num("fall.com_outside", "m", nonneg, "off",
          "also fallen: COM this far outside the base of support laterally (or off)"),
      num("fall.standing_com_ratio", "-", {0, 1, true, true}, "0.9",
          "a fallen run's measures end where the COM last fell below this fraction of its "
          "height or the XcoM left the base"),
      num("initial.<JOINT>.<COORD>", "deg", any, "0", "the coordinate's initial angle"),
      num("initial.root.vx", "m/s", any, "0", "the root segment's initial velocity, forward (+X)"),
      num("initial.root.vy", "m/s", any, "0", "the root segment's initial velocity, up (+Y)"),
      num("initial.root.vz", "m/s", any, "0",
          "the root segment's initial velocity, to the right (+Z)"),
      num("initial_rate.<JOINT>.<COORD>", "deg/s", any, "0", "the coordinate's initial rate"),
      num("excitation.<MUSCLE>", "-", unit, "the scenario's schedule",
          "a constant excitation (replaces the muscle's schedule)"),
      num("noise.excitation", "-", nonneg, "0",
          "motor noise: every substep e -> clamp(e (1 + sd n), 0, 1), n ~ N(0, 1); the sd"),
      num("noise.seed", "-", whole_seed(), "0", "the motor noise's seed (std::mt19937_64)"),
      // --- the posture controller ---
      word("controller.law",
           "explicit_pd | implicit_damping | implicit_pd | exact_damping | limited_damping",
           "implicit_damping", "the PD torque law (docs/posture-control.md)"),
      word("controller.gain_scaling", "subject | none", "subject",
           "gains follow the subject: kp ~ M g H, kd ~ M H^1.5 (1 at 1.741 m, 73 kg)"),
      word("controller.mobility", "model | simulation", "model",
           "the implicit laws' inverse effective inertias"),
      num("controller.kp_scale", "-", nonneg, "1", "multiplies every kp and the balance kp"),
      num("controller.kd_scale", "-", nonneg, "1", "multiplies every kd and the balance kd"),
      num("controller.balance.kp_x", "N m/m", nonneg, "pd_default_params()",
          "ankle balance on the COM's forward offset"),
      num("controller.balance.kd_x", "N m s/m", nonneg, "pd_default_params()",
          "ankle balance on the COM's forward velocity"),
      num("controller.balance.kp_z", "N m/m", nonneg, "pd_default_params()",
          "ankle balance on the COM's lateral offset"),
      num("controller.balance.kd_z", "N m s/m", nonneg, "pd_default_params()",
          "ankle balance on the COM's lateral velocity"),
      num("controller.kind.<KIND>.kp", "N m/rad", nonneg, "pd_default_params()", gain_doc),
      num("controller.kind.<KIND>.kd", "N m s/rad", nonneg, "pd_default_params()", gain_doc),
      num("controller.joint.<JOINT>.kp", "N m/rad", nonneg, "the kind's", gain_doc),
      num("controller.joint.<JOINT>.kd", "N m s/rad", nonneg, "the kind's", gain_doc),
      num("controller.coordinate.<JOINT>.<COORD>.kp", "N m/rad", nonneg, "the joint's", gain_doc),
      num("controller.coordinate.<JOINT>.<COORD>.kd", "N m s/rad", nonneg, "the joint's", gain_doc),
      // --- the muscle reflexes (kind reflex; defaults: reflex_default_params()) ---
      num("controller.reflex.sol_ta_gain", "-", any, "reflex_default_params()",
          "SOL's force inhibits TA on the same side"),
      num("controller.reflex.lean.kp", "1/rad", any, "reflex_default_params()",
          "trunk-lean PD on GLU, HAM and HFL"),
      num("controller.reflex.lean.kd", "s/rad", any, "reflex_default_params()",
          "trunk-lean PD, rate gain"),
      num("controller.reflex.lean.ref_deg", "deg", any, "reflex_default_params()",
          "trunk-lean reference (or start)"),
      num("controller.reflex.lean.delay", "s", nonneg, "reflex_default_params()",
          "trunk-lean loop delay"),
      num("controller.reflex.roll.kp", "1/rad", any, "reflex_default_params()",
          "pelvis-roll PD on HAB and HAD"),
      num("controller.reflex.roll.kd", "s/rad", any, "reflex_default_params()",
          "pelvis-roll PD, rate gain"),
      num("controller.reflex.roll.ref_deg", "deg", any, "reflex_default_params()",
          "pelvis-roll reference (or start)"),
      num("controller.reflex.roll.delay", "s", any, "reflex_default_params()",
          "pelvis-roll loop delay (< 0: the lean loop's)"),
      num("controller.reflex.com_balance.kp", "1/m", any, "reflex_default_params()",
          "COM balance loop on SOL and TA"),
      num("controller.reflex.com_balance.kd", "s/m", any, "reflex_default_params()",
          "COM balance loop, velocity gain"),
      num("controller.reflex.com_balance.delay", "s", nonneg, "reflex_default_params()",
          "COM balance loop delay"),
      num("controller.reflex.com_balance.inhibition", "-", unit, "reflex_default_params()",
          "COM loop's inhibition of the stretch reflexes"),
      num("controller.reflex.frontal_balance.kp", "1/m", any, "reflex_default_params()",
          "frontal COM loop on HAB and HAD"),
      num("controller.reflex.frontal_balance.kd", "s/m", any, "reflex_default_params()",
          "frontal COM loop, velocity gain"),
      num("controller.reflex.frontal_balance.delay", "s", nonneg, "reflex_default_params()",
          "frontal COM loop delay"),
      num("controller.reflex.frontal_balance.had_share", "-", unit, "reflex_default_params()",
          "HAD's share of the frontal loops"),
      num("controller.reflex.<TYPE>.prestim", "-", any, "reflex_default_params()",
          "a muscle type's constant stimulation"),
      num("controller.reflex.<TYPE>.force_gain", "-", any, "reflex_default_params()",
          "positive force feedback gain"),
      num("controller.reflex.<TYPE>.length_gain", "-", any, "reflex_default_params()",
          "stretch reflex gain"),
      num("controller.reflex.<TYPE>.length_offset", "l_opt", any, "reflex_default_params()",
          "stretch reflex threshold (or start)"),
      num("controller.reflex.<TYPE>.velocity_gain", "s", nonneg, "reflex_default_params()",
          "stretch velocity gain"),
      num("controller.reflex.<TYPE>.delay", "s", nonneg, "reflex_default_params()",
          "the reflex loop's delay"),
      // --- the model (the model file's values; a change re-resolves the model) ---
      model(num("subject.height", "m", pos, file, "the subject's height (rescales lengths)")),
      model(num("subject.mass", "kg", pos, file, "the subject's mass (rescales masses)")),
      model(
          num("subject.reference_height", "m", pos, file, "the height the file's values are for")),
      model(num("subject.reference_mass", "kg", pos, file, "the mass the file's values are for")),
      model(num("scale.length", "-", pos, file, "multiplies every length")),
      model(num("scale.mass", "-", pos, file, "multiplies every mass")),
      model(num("constants.w", "-", pos, file, "force-length width (Geyer & Herr)")),
      model(num("constants.c", "-", R::below(0), file, "force-length shape: ln(0.05)")),
      model(num("constants.N", "-", R::above(1), file, "eccentric force enhancement")),
      model(num("constants.K", "-", pos, file, "force-velocity curvature")),
      model(num("constants.eps_ref", "-", pos, file, "tendon reference strain")),
      model(num("constants.tau_act", "s", pos, file, "activation time constant")),
      model(num("constants.fl_exponent", "-", pos, file, "force-length exponent")),
      model(num("constants.a_min", "-", {0, 1, false, true}, file, "lowest activation")),
      model(num("constants.neural_delay", "s", nonneg, file, "excitation delay")),
      model(num("constants.solver_tolerance", "-", pos, file, "fibre solver tolerance")),
      model(num("constants.solver_max_iterations", "-", whole_count(), file,
                "fibre solver iterations")),
      model(num("segment.<SEGMENT>.length", "m", pos, file, "a capsule segment's length")),
      model(num("segment.<SEGMENT>.mass_fraction", "-", unit, file, "share of the body mass")),
      model(num("segment.<SEGMENT>.com", "-", unit, file, "COM along the length, from proximal")),
      model(num("segment.<SEGMENT>.radius", "m", pos, file, "capsule or sphere radius")),
      model(num("joint.<JOINT>.stiffness", "N m/rad", nonneg, file, "passive stiffness")),
      model(num("joint.<JOINT>.damping", "N m s/rad", nonneg, file, "passive damping")),
      model(word("joint.<JOINT>.locked", "true | false", file, "the joint is welded")),
      model(num("joint.<JOINT>.<COORD>.lo", "deg", any, file, "lower limit")),
      model(num("joint.<JOINT>.<COORD>.hi", "deg", any, file, "upper limit")),
      model(num("joint.<JOINT>.<COORD>.rest", "deg", any, file, "passive rest angle")),
      model(num("muscle.<MUSCLE>.f_max", "N", pos, file, "maximum isometric force")),
      model(num("muscle.<MUSCLE>.l_opt", "m", pos, file, "optimal fibre length")),
      model(num("muscle.<MUSCLE>.v_max", "l_opt/s", pos, file, "maximum shortening velocity")),
      model(num("muscle.<MUSCLE>.l_slack", "m", pos, file, "tendon slack length (or geometry)")),
      model(word("muscle.<MUSCLE>.solver", "newton_raphson | velocity_integration", file,
                 "the muscle's own fibre solver")),
      model(word("muscle.<MUSCLE>.path", "points | joint_angle", file,
                 "path kind (muscles that carry both)")),
      model(num("muscle.<MUSCLE>.point.<I>.at", "m", any, file,
                "path point I, \"x y z\" in its segment's frame")),
      model(num("platform.friction", "-", nonneg, file, "foot-platform friction coefficient")),
      model(num("platform.restitution", "-", unit, file, "foot-platform restitution")),
      model(num("platform.contact_stiffness", "N/m", nonneg, file, "contact stiffness (0: rigid)")),
      model(num("platform.contact_damping", "N s/m", nonneg, file, "contact damping")),
      model(num("platform.size.x", "m", pos, file, "platform box size forward")),
      model(num("platform.size.y", "m", pos, file, "platform box thickness")),
      model(num("platform.size.z", "m", pos, file, "platform box size lateral")),
      model(num("simulation.gravity", "m/s^2", nonneg, file, "gravity's magnitude")),
      model(word("simulation.leg_self_collision", "true | false", file,
                 "the legs collide with each other")),
  };
}

/// A bound as people write it: whole numbers in full ("1000000", not "1e+06").
std::string fmt(double v) {
  if (std::isfinite(v) && std::floor(v) == v && std::fabs(v) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  return xml::format_number(v);
}

}  // namespace

bool ValueRange::contains(double v) const {
  if (std::isnan(v)) return false;
  if (whole && std::floor(v) != v) return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string ValueRange::text() const {
  const bool has_lo = lo > -kInf, has_hi = hi < kInf;
  std::string t;
  if (has_lo && has_hi)
    t = "in " + std::string(lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hi_open ? ")" : "]");
  else if (has_lo)
    t = (lo_open ? "> " : ">= ") + fmt(lo);
  else if (has_hi)
    t = (hi_open ? "< " : "<= ") + fmt(hi);
  else
    t = "any";
  return whole ? "a whole number " + t : t;
}

std::string ValueRange::problem(double v) const {
  if (contains(v)) return "";
  return "must be " + text() + ", got " + fmt(v);
}

const std::vector<KeySpec>& key_specs() {
  static const std::vector<KeySpec> specs = [] {
    std::vector<KeySpec> all = make_specs(), walking;
    append_walking_key_specs(walking);
    auto at = all.begin();
    while (at != all.end() && !(at->model_value && at->pattern.rfind("subject.", 0) == 0)) ++at;
    all.insert(at, walking.begin(), walking.end());
    return all;
  }();
  return specs;
}

const KeySpec& key_spec(const std::string& pattern) {
  for (const KeySpec& k : key_specs())
    if (k.pattern == pattern) return k;
  throw std::logic_error("no key spec for '" + pattern + "'");
}

std::string key_table_markdown() {
  std::string out;
  bool model_part = false;
  auto header = [&out](const char* title) {
    out += std::string(title) +
           "\n\n| key | unit | values | default | meaning |\n|---|---|---|---|---|\n";
  };
  header("Scenario keys (the run, its controller, platform, recording):");
  for (const KeySpec& k : key_specs()) {
    if (k.model_value && !model_part && k.pattern.rfind("subject.", 0) == 0) {
      out += "\n";
      header("Model keys (a change re-resolves the model, as editing the model file would):");
      model_part = true;
    }
    std::string values = k.range.text();
    if (!k.values.empty()) {  // words: `a` \| `b`; a description as it is
      values.clear();
      std::string w;
      for (size_t i = 0; i <= k.values.size(); ++i) {
        if (i < k.values.size() && k.values.compare(i, 3, " | ") != 0) {
          w += k.values[i];
          continue;
        }
        values += (values.empty() ? "" : " \\| ") +
                  (w.find(' ') == std::string::npos ? "`" + w + "`" : w);
        w.clear();
        i += 2;
      }
    }
    out += "| `" + k.pattern + "` | " + (k.unit.empty() ? "" : k.unit) + " | " + values + " | " +
           k.default_text + " | " + k.doc + " |\n";
  }
  return out;
}

}  // namespace vibwalk::setup
