#include "scenario_excitations.hpp"

#include <filesystem>

#include "csv_table.hpp"

namespace vibwalk::setup {

std::string resolve_relative(const std::string& base_file, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute()) return file;
  const auto dir = std::filesystem::path(base_file).parent_path();
  return dir.empty() ? file : (dir / p).lexically_normal().string();
}

namespace {

using tinyxml2::XMLElement;

class ExcitationReader {
 public:
  explicit ExcitationReader(xml::Reader& r) : r_(r) {}

  size_t error_count() {
    size_t n = 0;
    for (const auto& d : r_.diag().all()) n += d.severity == Severity::error ? 1 : 0;
    return n;
  }

  void check_level(const XMLElement* e, const std::string& muscle, double lo, double hi) {
    if (lo < 0 || hi > 1)
      r_.error(e, "excitation of '" + muscle + "' must stay in [0, 1], got " +
                      xml::format_number(lo) + " to " + xml::format_number(hi));
  }

  double need(const XMLElement* e, const char* name, double fallback = 0, bool required = true) {
    const auto v = r_.number(e, name, required);
    return v ? *v : fallback;
  }

  void parse_excitations(const XMLElement* e, Scenario& s) {
    if (!e) return;
    r_.check_attributes(e, {"default"});
    r_.check_children(e, {"excitation"});
    s.default_excitation = r_.number_or(e, "default", 0.0);
    if (s.default_excitation < 0 || s.default_excitation > 1)
      r_.error(e, "attribute 'default' of <excitations> must be in [0, 1], got " +
                      xml::format_number(s.default_excitation));
    for (const XMLElement* x = e->FirstChildElement("excitation"); x;
         x = x->NextSiblingElement("excitation")) {
      parse_excitation(x, s);
    }
  }

  void parse_excitation(const XMLElement* x, Scenario& s) {
    ExcitationEntry entry;
    entry.line = x->GetLineNum();
    const auto muscle = r_.text(x, "muscle", true);
    const auto kind = r_.text(x, "kind", true);
    if (!muscle || !kind) return;
    entry.muscle = *muscle;
    ExcitationSchedule& sc = entry.schedule;
    const size_t errors_before = error_count();
    if (*kind == "constant") {
      r_.check_attributes(x, {"muscle", "kind", "value"});
      sc.kind = ScheduleKind::constant;
      sc.value = need(x, "value");
    } else if (*kind == "step") {
      r_.check_attributes(x, {"muscle", "kind", "before", "after", "at"});
      sc.kind = ScheduleKind::step;
      sc.before = need(x, "before");
      sc.after = need(x, "after");
      sc.at = need(x, "at");
    } else if (*kind == "ramp") {
      r_.check_attributes(x, {"muscle", "kind", "from", "to", "start", "end"});
      sc.kind = ScheduleKind::ramp;
      sc.from = need(x, "from");
      sc.to = need(x, "to");
      sc.start = need(x, "start");
      sc.end = need(x, "end");
      if (!(sc.end > sc.start))
        r_.error(x, "ramp of '" + entry.muscle + "': end must be after start, got start " +
                        xml::format_number(sc.start) + " s, end " + xml::format_number(sc.end) +
                        " s");
    } else if (*kind == "sine") {
      r_.check_attributes(x, {"muscle", "kind", "offset", "amplitude", "frequency", "phase"});
      sc.kind = ScheduleKind::sine;
      sc.offset = need(x, "offset");
      sc.amplitude = need(x, "amplitude");
      sc.frequency = need(x, "frequency");
      sc.phase_deg = need(x, "phase", 0, false);
      if (sc.frequency < 0)
        r_.error(x, "sine of '" + entry.muscle + "': frequency must be >= 0 Hz, got " +
                        xml::format_number(sc.frequency));
    } else if (*kind == "pulse") {
      r_.check_attributes(x, {"muscle", "kind", "low", "high", "period", "width", "start"});
      sc.kind = ScheduleKind::pulse;
      sc.low = need(x, "low");
      sc.high = need(x, "high");
      sc.period = need(x, "period");
      sc.width = need(x, "width");
      sc.start = need(x, "start", 0, false);
      if (!(sc.period > 0) || !(sc.width > 0) || sc.width > sc.period)
        r_.error(x, "pulse of '" + entry.muscle + "': needs period > 0 and 0 < width <= period, " +
                        "got period " + xml::format_number(sc.period) + " s, width " +
                        xml::format_number(sc.width) + " s");
    } else if (*kind == "table") {
      r_.check_attributes(x, {"muscle", "kind", "points"});
      sc.kind = ScheduleKind::table;
      const auto pts = r_.numbers(x, "points", true);
      if (pts) {
        if (pts->size() < 2 || pts->size() % 2 != 0) {
          r_.error(x, "table of '" + entry.muscle +
                          "': 'points' needs pairs of time [s] and excitation, got " +
                          std::to_string(pts->size()) + " numbers");
        } else {
          for (size_t k = 0; k < pts->size(); k += 2) {
            if (!sc.t.empty() && (*pts)[k] <= sc.t.back()) {
              r_.error(x, "table of '" + entry.muscle + "': times must increase, got " +
                              xml::format_number((*pts)[k]) + " after " +
                              xml::format_number(sc.t.back()));
              break;
            }
            sc.t.push_back((*pts)[k]);
            sc.e.push_back((*pts)[k + 1]);
          }
        }
      }
    } else if (*kind == "csv") {
      r_.check_attributes(x, {"muscle", "kind", "file", "column"});
      sc.kind = ScheduleKind::csv;
      const auto f = r_.text(x, "file", true);
      sc.column = r_.text(x, "column", false).value_or("");
      if (f) {
        sc.file = resolve_relative(r_.path(), *f);
        std::string err;
        const auto table = read_csv_table(sc.file, &err);
        if (!table) {
          r_.error(x, "cannot read the excitation CSV: " + err);
        } else {
          entry.csv_names = table->names;
          entry.csv_columns = table->columns;
          for (size_t k = 1; k < table->columns.size(); ++k)
            for (double v : table->columns[k])
              if (v < 0 || v > 1) {
                r_.error(x, "excitation CSV '" + *f + "' column '" + table->names[k] +
                                "' must stay in [0, 1], got " + xml::format_number(v));
                k = table->columns.size();
                break;
              }
        }
      }
    } else {
      r_.error(x,
               "attribute 'kind' of <excitation> must be constant, step, ramp, sine, pulse, "
               "table or csv, got '" +
                   *kind + "'");
      return;
    }
    if (error_count() == errors_before && sc.kind != ScheduleKind::csv)
      check_level(x, entry.muscle, sc.min_value(), sc.max_value());
    s.excitations.push_back(std::move(entry));
  }

 private:
  xml::Reader& r_;
};

}  // namespace

void read_excitations(xml::Reader& reader, const XMLElement* e, Scenario& s) {
  ExcitationReader(reader).parse_excitations(e, s);
}

}  // namespace vibwalk::setup
