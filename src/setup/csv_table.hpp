// A small numeric CSV table with a header line (excitation schedules): "time,NAME,...";
// blank lines and lines starting with '#' are skipped.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vibwalk::setup {

struct CsvTable {
  std::vector<std::string> names;            ///< header, first is the time column
  std::vector<std::vector<double>> columns;  ///< columns[k][row]
};

/// Reads `path`. On a problem returns nothing and sets `error` to "path:line: error: ...".
std::optional<CsvTable> read_csv_table(const std::string& path, std::string* error);
std::optional<CsvTable> parse_csv_table(const std::string& text, const std::string& path,
                                        std::string* error);

}  // namespace vibwalk::setup
