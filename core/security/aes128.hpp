// SPDX-License-Identifier: MIT
// AES-128 block encryption (FIPS-197), written for this project from the standard's definition.
// Only the forward cipher: CMAC (RFC 4493) never decrypts. The S-box is computed at compile time
// from its definition (multiplicative inverse in GF(2^8), then the affine map, FIPS-197 §5.1.1),
// so it lives in flash as 256 const bytes, with the 1 kB round table (T-table) built from it; the
// 11 round keys (176 B) are the only RAM. No heap,
// no data-dependent branches on key or state except the table indices. The usual software-AES
// cache-timing caveat: the Cortex-M4 has no data cache, the STM32F4's flash accelerator caches a
// few lines, but a frame leaves at a DW1000 delayed-TX time fixed before it is sealed, so the MCU's
// sealing time does not show on the air; say so if that moves.
#pragma once

#include <cstddef>
#include <cstdint>

namespace landloc::security {

inline constexpr size_t kAesBlockLength = 16;
inline constexpr size_t kAes128KeyLength = 16;

class Aes128 {
 public:
  // Key expansion (FIPS-197 §5.2): 44 words, once per key.
  void set_key(const uint8_t key[kAes128KeyLength]);
  // One block, FIPS-197 §5.1 (Cipher). `in` and `out` may be the same buffer.
  void encrypt(const uint8_t in[kAesBlockLength], uint8_t out[kAesBlockLength]) const;
  // Overwrite the round keys (e.g. when a key is withdrawn).
  void clear();

 private:
  uint8_t round_keys_[11 * kAesBlockLength] = {};
};

}  // namespace landloc::security
