// The recent history of every recorded channel, for the window's plots: one ring buffer per
// channel of the run's channel list (time first), sampled with the Plots panel's interval.
#pragma once

#include <string>
#include <vector>

#include "plot_buffer.hpp"
#include "vibwalk/sim/channels.hpp"

namespace vibwalk::app {

class ChannelHistory {
 public:
  /// Forgets every sample; keeps `capacity` samples of each of `channels`.
  void reset(const std::vector<Channel>& channels, int capacity);
  /// One sample: values in channel order, time first (setup::Run::current_row()).
  void push(const std::vector<double>& row);
  const std::vector<Channel>& channels() const { return channels_; }
  /// The channel's index, or -1.
  int index(const std::string& name) const;
  const RingBuffer& values(int i) const { return buffers_[static_cast<size_t>(i)]; }
  /// The time channel's samples (empty buffer when there is no channel).
  const RingBuffer& time() const;

 private:
  std::vector<Channel> channels_;
  std::vector<RingBuffer> buffers_;
  RingBuffer empty_{1};
};

}  // namespace vibwalk::app
