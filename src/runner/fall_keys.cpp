#include "fall_keys.hpp"

#include "xml_reader.hpp"

namespace vibwalk::runner {

namespace {

using Check = std::string (*)(double);

std::function<std::string(const std::string&)> number_into(double& ref, Check check) {
  return [&ref, check](const std::string& text) -> std::string {
    bool non_finite = false;
    const auto v = xml::parse_number(text, &non_finite);
    if (!v)
      return non_finite ? "must be a finite number, got '" + text + "'"
                        : "not a number: '" + text + "'";
    const std::string problem = check(*v);
    if (problem.empty()) ref = *v;
    return problem;
  };
}

std::string open_unit_interval(double v) {
  if (v > 0 && v < 1) return "";
  return "must be in (0, 1), got " + xml::format_number(v);
}

std::string non_negative(double v) {
  if (v >= 0) return "";
  return "must be >= 0, got " + xml::format_number(v);
}

}  // namespace

void add_fall_keys(std::vector<Parameter>& params, FallSpec& fall) {
  params.push_back({"fall.stop", "", false,
                    [&fall] { return std::string(fall.stop ? "true" : "false"); },
                    [&fall](const std::string& t) -> std::string {
                      if (t == "true" || t == "1")
                        fall.stop = true;
                      else if (t == "false" || t == "0")
                        fall.stop = false;
                      else
                        return "must be true or false, got '" + t + "'";
                      return "";
                    }});
  params.push_back({"fall.com_ratio", "-", false,
                    [&fall] { return xml::format_number(fall.com_ratio); },
                    number_into(fall.com_ratio, open_unit_interval)});
  params.push_back({"fall.contact_tolerance", "m", false,
                    [&fall] { return xml::format_number(fall.contact_tolerance); },
                    number_into(fall.contact_tolerance, non_negative)});
  params.push_back({"fall.com_outside", "m", false,
                    [&fall] {
                      return fall.com_outside < 0 ? std::string("off")
                                                  : xml::format_number(fall.com_outside);
                    },
                    [&fall](const std::string& t) -> std::string {
                      if (t == "off") {
                        fall.com_outside = -1;
                        return "";
                      }
                      double v = 0;
                      const std::string p = number_into(v, non_negative)(t);
                      if (!p.empty()) return p + " (or off)";
                      fall.com_outside = v;
                      return "";
                    }});
}

}  // namespace vibwalk::runner
