#include "csv_table.hpp"

#include <fstream>
#include <sstream>

#include "vibwalk/io/input_file.hpp"
#include "xml_reader.hpp"

namespace vibwalk::setup {

namespace {

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace

std::optional<CsvTable> parse_csv_table(const std::string& text, const std::string& path,
                                        std::string* error) {
  auto fail = [&](int line, const std::string& msg) {
    if (error)
      *error = path + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": error: " + msg;
    return std::nullopt;
  };
  CsvTable table;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto cells = split_commas(line);
    if (table.names.empty()) {
      if (cells.size() < 2) return fail(n, "the header needs a time column and at least one more");
      for (const auto& c : cells)
        if (c.empty()) return fail(n, "empty column name in the header");
      table.names = cells;
      table.columns.assign(cells.size(), {});
      continue;
    }
    if (cells.size() != table.names.size())
      return fail(n, "expected " + std::to_string(table.names.size()) + " values, got " +
                         std::to_string(cells.size()));
    for (size_t k = 0; k < cells.size(); ++k) {
      const auto v = xml::parse_number(cells[k]);
      if (!v) return fail(n, "not a finite number: '" + cells[k] + "'");
      if (k == 0 && !table.columns[0].empty() && *v <= table.columns[0].back())
        return fail(n, "time must increase, got " + cells[k] + " after " +
                           xml::format_number(table.columns[0].back()));
      table.columns[k].push_back(*v);
    }
  }
  if (table.names.empty()) return fail(0, "no header line");
  if (table.columns[0].empty()) return fail(0, "no data rows");
  return table;
}

std::optional<CsvTable> read_csv_table(const std::string& path, std::string* error) {
  io::InputError e;
  const auto text = io::read_input_file(path, "CSV file", &e);
  if (!text) {
    if (error)
      *error = path + (e.line > 0 ? ":" + std::to_string(e.line) : "") + ": error: " + e.message;
    return std::nullopt;
  }
  return parse_csv_table(*text, path, error);
}

}  // namespace vibwalk::setup
