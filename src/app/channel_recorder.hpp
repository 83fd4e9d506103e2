// "Record": writes the run's recorded channels while the window runs (the run's selection
// of RecordChannels: time, <MUSCLE>.excitation ... .f_be, then the body state's channels)
// through the headless runner's streamed files (runner::OutputFiles: DIR/channels.csv and
// DIR/channels.sto, written as .part and renamed at stop()), so that the window and
// vibwalk-run write the same bytes for the same run.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vibwalk/sim/channels.hpp"

namespace vibwalk::runner {
class OutputFiles;
}  // namespace vibwalk::runner

namespace vibwalk::app {

class ChannelRecorder {
 public:
  ChannelRecorder();
  ~ChannelRecorder();

  /// Starts writing `channels` into `dir` (created if needed), one row every `every`
  /// substeps; `name` is the STO's name line (runner::storage_name of the scenario's).
  bool start(const std::vector<Channel>& channels, const std::string& dir, long every,
             std::string* error, const std::string& name = "channels");
  /// True when a row is due at substep `step` (recording and a multiple of the interval).
  bool due(long step) const { return files_ && step % every_ == 0; }
  /// Writes one row (values in channel order, time first).
  void write(const std::vector<double>& row);
  /// Closes and renames the files. Nothing happens when not recording.
  bool stop(std::string* error);

  bool recording() const { return files_ != nullptr; }
  long rows() const;
  const std::string& dir() const { return dir_; }
  /// The channel names of the file being written (time first).
  std::vector<std::string> channel_names() const;

 private:
  std::vector<Channel> channels_;
  std::unique_ptr<runner::OutputFiles> files_;
  std::string dir_;
  long every_ = 1;
  bool write_failed_ = false;
};

}  // namespace vibwalk::app
