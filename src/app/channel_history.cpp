#include "channel_history.hpp"

namespace vibwalk::app {

void ChannelHistory::reset(const std::vector<Channel>& channels, int capacity) {
  channels_ = channels;
  buffers_.assign(channels.size(), RingBuffer(capacity));
}

void ChannelHistory::push(const std::vector<double>& row) {
  for (size_t i = 0; i < buffers_.size() && i < row.size(); ++i)
    buffers_[i].push(static_cast<float>(row[i]));
}

int ChannelHistory::index(const std::string& name) const {
  for (size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i].name == name) return static_cast<int>(i);
  return -1;
}

const RingBuffer& ChannelHistory::time() const {
  return buffers_.empty() ? empty_ : buffers_[0];
}

}  // namespace vibwalk::app
