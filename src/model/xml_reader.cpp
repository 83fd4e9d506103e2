#include "xml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "vibwalk/io/input_file.hpp"
#include "vibwalk/model/names.hpp"

namespace vibwalk::xml {

std::optional<double> parse_number(const std::string& s, bool* non_finite) {
  if (non_finite) *non_finite = false;
  const char* begin = s.c_str();
  while (*begin == ' ' || *begin == '\t' || *begin == '\n' || *begin == '\r') ++begin;
  if (*begin == '\0') return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r') ++end;
  if (end == begin || *end != '\0') return std::nullopt;
  if (!std::isfinite(v) || errno == ERANGE) {
    if (non_finite) *non_finite = true;
    return std::nullopt;
  }
  return v;
}

std::string format_number(double v) {
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string format_vec3(const Eigen::Vector3d& v) {
  return format_number(v.x()) + " " + format_number(v.y()) + " " + format_number(v.z());
}

namespace {

/// tinyxml2's error in plain words.
const char* plain_xml_error(tinyxml2::XMLError id) {
  switch (id) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      return "the file holds no XML element (it is empty or only whitespace)";
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      return "an element is malformed or not closed";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      return "an attribute is malformed (name=\"value\" expected)";
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      return "malformed text between elements";
    case tinyxml2::XML_ERROR_PARSING_CDATA:
      return "a CDATA section is not closed";
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
      return "a comment is not closed (-->)";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
      return "the <?...?> declaration is malformed";
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN:
      return "a <!...> part is malformed";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      return "an end tag does not match its start tag";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
      return "elements are nested too deeply";
    default:
      return "the text is not well-formed XML";
  }
}

}  // namespace

bool parse_document(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& path,
                    Diagnostics& diag) {
  int bad_line = 0;
  std::size_t bad_byte = 0;
  if (!io::valid_utf8(text, &bad_line, &bad_byte)) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(text[bad_byte]));
    diag.error(path, bad_line, std::string("the file is not valid UTF-8 (byte ") + hex + ")");
    return false;
  }
  if (doc.Parse(text.c_str(), text.size()) == tinyxml2::XML_SUCCESS) return true;
  // tinyxml2's own text ("Error=XML_ERROR_... ErrorID=13 (0xd) Line number=0") is not for
  // users: plain words, and line 1 when it gives none.
  diag.error(path, std::max(1, doc.ErrorLineNum()),
             std::string("malformed XML: ") + plain_xml_error(doc.ErrorID()));
  return false;
}

const tinyxml2::XMLElement* Reader::root(const tinyxml2::XMLDocument& doc, const char* expected) {
  const tinyxml2::XMLElement* r = doc.RootElement();
  if (!r) {
    diag_.error(path_, 1, "the file has no root element");
    return nullptr;
  }
  if (std::string(r->Name()) != expected) {
    error(r, std::string("root element is <") + r->Name() + ">, expected <" + expected + ">");
    return nullptr;
  }
  return r;
}

void Reader::error(const tinyxml2::XMLElement* e, const std::string& message) {
  diag_.error(path_, e ? e->GetLineNum() : 0, message);
}

void Reader::warning(const tinyxml2::XMLElement* e, const std::string& message) {
  diag_.warning(path_, e ? e->GetLineNum() : 0, message);
}

void Reader::check_attributes(const tinyxml2::XMLElement* e,
                              const std::vector<std::string>& known) {
  for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    bool ok = false;
    for (const auto& k : known) ok = ok || k == name;
    if (ok) continue;
    warning(e,
            "unknown attribute '" + name + "' of <" + e->Name() + ">" + did_you_mean(name, known));
  }
}

void Reader::check_children(const tinyxml2::XMLElement* e, const std::vector<std::string>& known) {
  for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string name = c->Name();
    bool ok = false;
    for (const auto& k : known) ok = ok || k == name;
    if (ok) continue;
    std::string msg = "unknown element <" + name + "> in <" + e->Name() + ">";
    const std::string near = nearest_name(name, known);
    if (!near.empty()) msg += " (did you mean <" + near + ">?)";
    warning(c, msg);
  }
}

std::optional<std::string> Reader::text(const tinyxml2::XMLElement* e, const char* name,
                                        bool required) {
  const char* v = e->Attribute(name);
  if (!v) {
    if (required)
      error(e, std::string("<") + e->Name() + "> is missing required attribute '" + name + "'");
    return std::nullopt;
  }
  return std::string(v);
}

std::optional<double> Reader::number(const tinyxml2::XMLElement* e, const char* name,
                                     bool required) {
  const auto s = text(e, name, required);
  if (!s) return std::nullopt;
  bool non_finite = false;
  const auto v = parse_number(*s, &non_finite);
  if (!v) {
    if (non_finite)
      error(e, std::string("attribute '") + name + "' of <" + e->Name() +
                   "> must be a finite number, got '" + *s + "'");
    else
      error(e, std::string("attribute '") + name + "' of <" + e->Name() + "> is not a number: '" +
                   *s + "'");
  }
  return v;
}

double Reader::number_or(const tinyxml2::XMLElement* e, const char* name, double fallback) {
  if (!e) return fallback;
  const auto v = number(e, name, false);
  return v ? *v : fallback;
}

std::optional<int> Reader::integer(const tinyxml2::XMLElement* e, const char* name, bool required) {
  const auto v = number(e, name, required);
  if (!v) return std::nullopt;
  if (std::floor(*v) != *v || std::fabs(*v) > 1e9) {
    error(e, std::string("attribute '") + name + "' of <" + e->Name() +
                 "> must be an integer, got '" + *text(e, name, false) + "'");
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

std::optional<bool> Reader::boolean(const tinyxml2::XMLElement* e, const char* name,
                                    bool required) {
  const auto s = text(e, name, required);
  if (!s) return std::nullopt;
  if (*s == "true" || *s == "1") return true;
  if (*s == "false" || *s == "0") return false;
  error(e, std::string("attribute '") + name + "' of <" + e->Name() +
               "> must be true or false, got '" + *s + "'");
  return std::nullopt;
}

std::optional<std::vector<double>> Reader::numbers(const tinyxml2::XMLElement* e, const char* name,
                                                   bool required, size_t count) {
  const auto s = text(e, name, required);
  if (!s) return std::nullopt;
  std::istringstream in(*s);
  std::vector<double> out;
  std::string token;
  while (in >> token) {
    bool non_finite = false;
    const auto v = parse_number(token, &non_finite);
    if (!v) {
      error(e, std::string("attribute '") + name + "' of <" + e->Name() +
                   (non_finite ? "> must hold finite numbers, got '" : "> is not a number: '") +
                   token + "'");
      return std::nullopt;
    }
    out.push_back(*v);
  }
  if (count > 0 && out.size() != count) {
    error(e, std::string("attribute '") + name + "' of <" + e->Name() + "> needs " +
                 std::to_string(count) + " numbers, got " + std::to_string(out.size()));
    return std::nullopt;
  }
  return out;
}

std::optional<Eigen::Vector3d> Reader::vec3(const tinyxml2::XMLElement* e, const char* name,
                                            bool required) {
  const auto v = numbers(e, name, required, 3);
  if (!v) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

}  // namespace vibwalk::xml
