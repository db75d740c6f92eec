// SPDX-License-Identifier: MIT
#include "core/uwb/send_frame.hpp"

namespace landloc::uwb {

RadioStatus send_frame(Radio& radio, const Frame& frame, TxRequest options, FrameAuth* auth) {
  uint8_t bytes[kMaxFrameLength];
  const size_t n = auth != nullptr ? auth->seal(frame, bytes, sizeof bytes) : encode_frame(frame, bytes, sizeof bytes);
  if (n == 0) return RadioStatus::InvalidArgument;
  options.data = bytes;
  options.length = static_cast<uint16_t>(n);
  return radio.transmit(options);  // the radio copies the bytes before returning
}

}  // namespace landloc::uwb
