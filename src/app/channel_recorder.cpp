#include "channel_recorder.hpp"

#include <filesystem>

#include "vibwalk/runner/output_files.hpp"

namespace vibwalk::app {

ChannelRecorder::ChannelRecorder() = default;
ChannelRecorder::~ChannelRecorder() {
  stop(nullptr);
}

bool ChannelRecorder::start(const std::vector<Channel>& channels, const std::string& dir,
                            long every, std::string* error, const std::string& name) {
  stop(nullptr);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    if (error) *error = dir + ": error: cannot create the folder: " + ec.message();
    return false;
  }
  auto files = std::make_unique<runner::OutputFiles>();
  runner::ChannelFileOptions options;
  options.sto_name = name;
  if (!files->open(dir, channels, error, options)) return false;
  channels_ = channels;
  files_ = std::move(files);
  dir_ = dir;
  every_ = every > 0 ? every : 1;
  write_failed_ = false;
  return true;
}

void ChannelRecorder::write(const std::vector<double>& row) {
  if (files_ && !files_->write_row(row)) write_failed_ = true;
}

bool ChannelRecorder::stop(std::string* error) {
  if (!files_) return true;
  std::string e;
  bool ok = files_->finish(&e) && !write_failed_;
  if (!ok && e.empty()) e = dir_ + ": error: writing the channels failed";
  if (!ok && error) *error = e;
  files_.reset();
  return ok;
}

long ChannelRecorder::rows() const {
  return files_ ? files_->rows() : 0;
}

std::vector<std::string> ChannelRecorder::channel_names() const {
  std::vector<std::string> out;
  for (const auto& c : channels_) out.push_back(c.name);
  return out;
}

}  // namespace vibwalk::app
