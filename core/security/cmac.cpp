// SPDX-License-Identifier: MIT
#include "core/security/cmac.hpp"

namespace landloc::security {
namespace {

// out = in << 1, ⊕ Rb (0x87 in the last byte) when the MSB of `in` was set (RFC 4493 §2.3).
void double_block(const uint8_t* in, uint8_t* out) {
  const uint8_t carry = static_cast<uint8_t>(in[0] >> 7);
  for (size_t i = 0; i + 1 < kAesBlockLength; ++i) out[i] = static_cast<uint8_t>((in[i] << 1) | (in[i + 1] >> 7));
  out[kAesBlockLength - 1] = static_cast<uint8_t>((in[kAesBlockLength - 1] << 1) ^ (carry ? 0x87 : 0x00));
}

}  // namespace

void Cmac::set_key(const uint8_t key[kAes128KeyLength]) {
  aes_.set_key(key);
  uint8_t l[kAesBlockLength] = {};
  aes_.encrypt(l, l);  // L = AES-128(K, 0^128)
  double_block(l, k1_);
  double_block(k1_, k2_);
  has_key_ = true;
}

void Cmac::compute(const uint8_t* message, size_t length, uint8_t tag[kCmacLength]) const {
  // n blocks, the last one complete or padded with 10…0 (RFC 4493 §2.4 steps 2–4).
  const size_t blocks = length == 0 ? 1 : (length + kAesBlockLength - 1) / kAesBlockLength;
  const bool last_complete = length != 0 && length % kAesBlockLength == 0;
  uint8_t x[kAesBlockLength] = {};
  for (size_t b = 0; b + 1 < blocks; ++b) {
    for (size_t i = 0; i < kAesBlockLength; ++i) x[i] = static_cast<uint8_t>(x[i] ^ message[b * kAesBlockLength + i]);
    aes_.encrypt(x, x);
  }
  const size_t start = (blocks - 1) * kAesBlockLength;
  const size_t rest = length - start;
  const uint8_t* subkey = last_complete ? k1_ : k2_;
  for (size_t i = 0; i < kAesBlockLength; ++i) {
    uint8_t m = 0;
    if (i < rest) {
      m = message[start + i];
    } else if (i == rest) {
      m = 0x80;
    }
    x[i] = static_cast<uint8_t>(x[i] ^ m ^ subkey[i]);
  }
  aes_.encrypt(x, tag);
}

bool Cmac::verify(const uint8_t* message, size_t length, const uint8_t* tag, size_t tag_length) const {
  if (tag == nullptr || tag_length == 0 || tag_length > kCmacLength) return false;
  uint8_t full[kCmacLength];
  compute(message, length, full);
  uint8_t diff = 0;
  for (size_t i = 0; i < tag_length; ++i) diff = static_cast<uint8_t>(diff | (full[i] ^ tag[i]));
  return diff == 0;
}

void Cmac::clear() {
  aes_.clear();
  volatile uint8_t* a = k1_;
  volatile uint8_t* b = k2_;
  for (size_t i = 0; i < kAesBlockLength; ++i) {
    a[i] = 0;
    b[i] = 0;
  }
  has_key_ = false;
}

}  // namespace landloc::security
