// SPDX-License-Identifier: MIT
#include "core/swarm/broadcast_twr/broadcast_auth.hpp"

#include "core/uwb/frame.hpp"

namespace landloc::swarm {

size_t seal_broadcast(uwb::FrameAuth* auth, uint8_t* frame, size_t length, size_t capacity) {
  if (length == 0 || auth == nullptr) return length;
  return auth->seal_encoded(frame, length, capacity);
}

BroadcastOpen open_broadcast(uwb::FrameAuth* auth, uint8_t type, const uint8_t* data, size_t frame_length, uint8_t* plain,
                             size_t* plain_length) {
  if (data == nullptr || plain == nullptr || plain_length == nullptr || frame_length < uwb::kMinFrameLength ||
      frame_length > uwb::kMaxFrameLength || data[0] != uwb::kControlByte ||
      (data[3] & static_cast<uint8_t>(~uwb::kAuthFlag)) != type) {
    return BroadcastOpen::NotOurs;
  }
  if (auth == nullptr) {
    if (data[3] != type) return BroadcastOpen::NotOurs;  // flagged: a secured swarm's frame, not ours
    for (size_t i = 0; i < frame_length; ++i) plain[i] = data[i];
    *plain_length = frame_length;
    return BroadcastOpen::Ok;
  }
  const uwb::OpenResult r = auth->open_encoded(data, frame_length, plain, plain_length);
  if (r.status == uwb::OpenStatus::Rejected) return BroadcastOpen::Rejected;
  return r.status == uwb::OpenStatus::Ok ? BroadcastOpen::Ok : BroadcastOpen::NotOurs;
}

}  // namespace landloc::swarm
