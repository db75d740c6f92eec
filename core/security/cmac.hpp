// SPDX-License-Identifier: MIT
// AES-CMAC (RFC 4493 = NIST SP 800-38B with AES-128), written for this project from the RFC's
// algorithm description. The subkeys K1, K2 are derived once per key (RFC 4493 §2.3); a MAC is
// then one AES call per started 16-byte block of the message. Truncation keeps the leading bytes
// (SP 800-38B §5.5: the MSBs). No heap; 208 bytes of state per key.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/security/aes128.hpp"

namespace landloc::security {

inline constexpr size_t kCmacLength = 16;

class Cmac {
 public:
  void set_key(const uint8_t key[kAes128KeyLength]);
  bool has_key() const { return has_key_; }
  // The full 16-byte tag of `length` bytes at `message` (`message` may be null when length is 0).
  void compute(const uint8_t* message, size_t length, uint8_t tag[kCmacLength]) const;
  // Compare the first `tag_length` (1…16) bytes of the MAC with `tag`, in time independent of
  // where they differ.
  bool verify(const uint8_t* message, size_t length, const uint8_t* tag, size_t tag_length) const;
  void clear();

 private:
  Aes128 aes_;
  uint8_t k1_[kAesBlockLength] = {};
  uint8_t k2_[kAesBlockLength] = {};
  bool has_key_ = false;
};

}  // namespace landloc::security
