// The scenario's names checked against the loaded model.
#include <algorithm>
#include <cmath>
#include <set>

#include "vibwalk/model/names.hpp"
#include "vibwalk/setup/scenario.hpp"
#include "xml_reader.hpp"

namespace vibwalk::setup {

namespace {

std::vector<std::string> segment_names(const Model& model) {
  std::vector<std::string> names;
  for (const auto& seg : model.segments) names.push_back(seg.name);
  return names;
}

}  // namespace

bool resolve_against_model(Scenario& s, const Model& model, Diagnostics& diag) {
  Diagnostics local;
  if (s.root_held && model.segment_index(s.held_segment) < 0)
    local.error(s.path, s.root_line,
                "<root>: unknown segment '" + s.held_segment + "'" +
                    did_you_mean(s.held_segment, segment_names(model)));

  std::vector<std::string> coords;
  for (const auto& j : model.joints)
    if (j.dof() > 0)
      for (const auto& c : j.coords) coords.push_back(j.name + "." + c.name);
  s.initial_deg.clear();
  for (const InitialAngle& a : s.initial) {
    bool known = false;
    for (const auto& c : coords) known = known || c == a.coordinate;
    if (!known) {
      local.error(s.path, a.line,
                  "<angle>: '" + a.coordinate + "' is not an unlocked joint coordinate" +
                      did_you_mean(a.coordinate, coords));
      continue;
    }
    bool replaced = false;
    for (auto& kv : s.initial_deg)
      if (kv.first == a.coordinate) {
        kv.second = a.deg;
        replaced = true;
      }
    if (!replaced) s.initial_deg.emplace_back(a.coordinate, a.deg);
    const auto dot = a.coordinate.find('.');
    const Joint& j =
        model.joints[static_cast<size_t>(model.joint_index(a.coordinate.substr(0, dot)))];
    for (const auto& c : j.coords)
      if (c.name == a.coordinate.substr(dot + 1) && (a.deg < c.lo_deg || a.deg > c.hi_deg))
        local.warning(s.path, a.line,
                      "<angle>: " + a.coordinate + " = " + xml::format_number(a.deg) +
                          " deg is outside its limits [" + xml::format_number(c.lo_deg) + ", " +
                          xml::format_number(c.hi_deg) + "]");
  }

  std::vector<std::string> kinds, joints;
  for (const auto& j : model.joints) {
    joints.push_back(j.name);
    if (std::find(kinds.begin(), kinds.end(), j.kind) == kinds.end()) kinds.push_back(j.kind);
  }
  for (const GainEntry& g : s.control.gains) {
    const auto& known = g.scope == GainScope::kind    ? kinds
                        : g.scope == GainScope::joint ? joints
                                                      : coords;
    if (std::find(known.begin(), known.end(), g.name) == known.end())
      local.error(s.path, g.line,
                  std::string("<gain>: unknown ") +
                      (g.scope == GainScope::kind    ? "joint kind"
                       : g.scope == GainScope::joint ? "joint"
                                                     : "unlocked joint coordinate") +
                      " '" + g.name + "'" + did_you_mean(g.name, known));
  }
  for (const InitialAngle& t : s.control.targets)
    if (std::find(coords.begin(), coords.end(), t.coordinate) == coords.end())
      local.error(s.path, t.line,
                  "<target>: '" + t.coordinate + "' is not an unlocked joint coordinate" +
                      did_you_mean(t.coordinate, coords));

  const ReflexSpec& rs = s.control.reflex;
  const std::vector<std::string> types = reflex_muscle_types(model);
  std::set<std::string> reported;
  for (const auto& [key, v] : rs.values) {
    bool global = false;
    for (const ReflexField& f : reflex_global_fields()) global = global || f.key == key;
    const std::string type = key.substr(0, key.find('.'));
    if (global || std::find(types.begin(), types.end(), type) != types.end() ||
        !reported.insert(type).second)
      continue;
    const auto line = rs.lines.find(key);
    local.error(
        s.path, line == rs.lines.end() ? 0 : line->second,
        "<reflex>: the model has no muscle of type '" + type + "'" + did_you_mean(type, types));
  }
  if (!rs.lean_segment.empty() && model.segment_index(rs.lean_segment) < 0)
    local.error(s.path, rs.lean_line,
                "<lean>: unknown segment '" + rs.lean_segment + "'" +
                    did_you_mean(rs.lean_segment, segment_names(model)));

  std::vector<std::string> muscles;
  for (const auto& m : model.muscles) muscles.push_back(m.name);
  s.muscle_schedules.assign(model.muscles.size(),
                            ExcitationSchedule::constant_value(s.default_excitation));
  for (const ExcitationEntry& e : s.excitations) {
    std::vector<size_t> hits;
    for (size_t i = 0; i < muscles.size(); ++i)
      if (is_glob(e.muscle) ? glob_match(e.muscle, muscles[i]) : e.muscle == muscles[i])
        hits.push_back(i);
    if (hits.empty()) {
      local.error(s.path, e.line,
                  is_glob(e.muscle) ? "<excitation>: pattern '" + e.muscle + "' matches no muscle"
                                    : "<excitation>: unknown muscle '" + e.muscle + "'" +
                                          did_you_mean(e.muscle, muscles));
      continue;
    }
    for (size_t i : hits) {
      ExcitationSchedule sc = e.schedule;
      if (sc.kind == ScheduleKind::csv) {
        const std::string col = sc.column.empty() ? muscles[i] : sc.column;
        size_t k = 0;
        for (size_t c = 1; c < e.csv_names.size(); ++c)
          if (e.csv_names[c] == col) k = c;
        if (k == 0) {
          local.error(s.path, e.line,
                      "<excitation>: CSV '" + sc.file + "' has no column '" + col + "'" +
                          did_you_mean(col, e.csv_names));
          continue;
        }
        sc.column = col;
        sc.t = e.csv_columns[0];
        sc.e = e.csv_columns[k];
      }
      s.muscle_schedules[i] = sc;
    }
  }
  const bool ok = !local.has_errors();
  diag.append(local);
  return ok;
}

std::optional<PlatformMotion> make_platform_motion(const PlatformSpec& spec, std::string* error) {
  PlatformMotion m;
  switch (spec.kind) {
    case PlatformKind::still:
    case PlatformKind::none:
      break;
    case PlatformKind::sine:
      m = PlatformMotion::sine(spec.sine.amplitude, spec.sine.frequency, spec.sine.phase_deg);
      break;
    case PlatformKind::sines:
      m = PlatformMotion::sines(spec.sines);
      break;
    case PlatformKind::csv: {
      auto csv = PlatformMotion::from_csv(spec.file, error);
      if (!csv) return std::nullopt;
      m = *csv;
      break;
    }
  }
  if (!spec.roll.empty()) m.with_roll(spec.roll);
  m.with_ramp(spec.ramp);
  return m;
}

}  // namespace vibwalk::setup
