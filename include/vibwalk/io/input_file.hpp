// Reading an input file (model, scenario, CSV) whole, safely: only a regular file (a FIFO,
// a device or a folder is refused before anything is read), at most a size limit, and
// only valid UTF-8. One helper for every reader, so every input gets the same checks and
// the same plain messages (docs/cli.md "Input files").
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace vibwalk::io {

/// The largest input file read [bytes]: 64 MiB. The largest bundled input (a model) is
/// 24 kB; 64 MiB holds 3.5 million CSV rows "t,z" of 19 bytes (58 min at 1 kHz).
constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;

/// Why a file was not read: `line` > 0 for invalid UTF-8 (1-based), else 0; `message`
/// without the path, e.g. "cannot open the model file: No such file or directory".
struct InputError {
  int line = 0;
  std::string message;
};

/// The file's bytes, or nothing and `error`. `what` names the file in messages
/// ("model file", "scenario file", "CSV file").
std::optional<std::string> read_input_file(const std::string& path, const std::string& what,
                                           InputError* error, std::size_t limit = kMaxInputBytes);

/// True when `text` is valid UTF-8 (no overlong forms, surrogates or code points past
/// U+10FFFF). Otherwise `line` (1-based) and `byte` (offset) of the first bad byte.
bool valid_utf8(const std::string& text, int* line = nullptr, std::size_t* byte = nullptr);

/// The problem with `text` as UTF-8 in plain words ("" when valid), for --set values and
/// names: "is not valid UTF-8 (byte 0xe9 at offset 3)".
std::string utf8_problem(const std::string& text);

}  // namespace vibwalk::io
