#include "vibwalk/runner/output_files.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vibwalk/model/number_format.hpp"

namespace vibwalk::runner {

namespace {

std::string sys_error(const std::string& path, const char* what) {
  return path + ": error: " + what + ": " + std::strerror(errno);
}

bool rename_part(const std::string& part, const std::string& path, std::string* error) {
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec && error) *error = path + ": error: cannot rename " + part + ": " + ec.message();
  return !ec;
}

}  // namespace

OutputFiles::~OutputFiles() {
  if (csv_) std::fclose(csv_);
  if (sto_rows_) std::fclose(sto_rows_);
}

bool OutputFiles::open(const std::string& dir, const std::vector<Channel>& channels,
                       std::string* error) {
  dir_ = dir;
  channels_ = channels;
  stats_.assign(channels.size(), {});
  const std::string csv = dir + "/channels.csv.part";
  const std::string rows = dir + "/channels.sto.rows.part";
  csv_ = std::fopen(csv.c_str(), "wb");
  if (!csv_) {
    if (error) *error = sys_error(csv, "cannot write");
    return false;
  }
  sto_rows_ = std::fopen(rows.c_str(), "wb");
  if (!sto_rows_) {
    if (error) *error = sys_error(rows, "cannot write");
    return false;
  }
  line_.clear();
  for (size_t i = 0; i < channels.size(); ++i) line_ += (i ? "," : "") + channels[i].name;
  line_ += '\n';
  ok_ = std::fwrite(line_.data(), 1, line_.size(), csv_) == line_.size();
  return ok_;
}

bool OutputFiles::write_row(const std::vector<double>& values) {
  if (!csv_ || !sto_rows_) return false;
  line_.clear();
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) line_ += ',';
    append_double(line_, values[i]);
  }
  line_ += '\n';
  ok_ = ok_ && std::fwrite(line_.data(), 1, line_.size(), csv_) == line_.size();
  std::replace(line_.begin(), line_.end(), ',', '\t');
  ok_ = ok_ && std::fwrite(line_.data(), 1, line_.size(), sto_rows_) == line_.size();
  for (size_t i = 0; i < values.size() && i < stats_.size(); ++i) {
    ChannelStats& s = stats_[i];
    if (rows_ == 0) {
      s.min = s.max = values[i];
    } else {
      s.min = std::min(s.min, values[i]);
      s.max = std::max(s.max, values[i]);
    }
    s.final = values[i];
  }
  ++rows_;
  return ok_;
}

bool OutputFiles::finish(std::string* error) {
  if (!csv_ || !sto_rows_) return false;
  const bool flushed = std::fclose(csv_) == 0;
  csv_ = nullptr;
  const bool flushed_rows = std::fclose(sto_rows_) == 0;
  sto_rows_ = nullptr;
  if (!ok_ || !flushed || !flushed_rows) {
    if (error) *error = dir_ + ": error: writing the channel files failed";
    return false;
  }
  const std::string rows = dir_ + "/channels.sto.rows.part";
  const std::string sto_part = dir_ + "/channels.sto.part";
  {
    std::ofstream out(sto_part, std::ios::binary | std::ios::trunc);
    out << "channels\nversion=1\nnRows=" << rows_ << "\nnColumns=" << channels_.size()
        << "\ninDegrees=yes\nendheader\n";
    for (size_t i = 0; i < channels_.size(); ++i) out << (i ? "\t" : "") << channels_[i].name;
    out << '\n';
    std::ifstream in(rows, std::ios::binary);
    out << in.rdbuf();
    if (!out) {
      if (error) *error = sto_part + ": error: cannot write";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::remove(rows, ec);
  return rename_part(dir_ + "/channels.csv.part", dir_ + "/channels.csv", error) &&
         rename_part(sto_part, dir_ + "/channels.sto", error);
}

bool write_file_atomically(const std::string& path, const std::string& text, std::string* error) {
  const std::string part = path + ".part";
  {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      if (error) *error = part + ": error: cannot write";
      return false;
    }
  }
  return rename_part(part, path, error);
}

std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string fnv1a64_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  return fnv1a64(s.str());
}

}  // namespace vibwalk::runner
