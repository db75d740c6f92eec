// SPDX-License-Identifier: MIT
#include "core/security/aes128.hpp"

namespace landloc::security {
namespace {

// Multiplication by x in GF(2^8) modulo x^8 + x^4 + x^3 + x + 1 (FIPS-197 §4.2.1).
constexpr uint8_t xtime(uint8_t b) { return static_cast<uint8_t>((b << 1) ^ ((b & 0x80) ? 0x1B : 0x00)); }

constexpr uint8_t gf_mul(uint8_t a, uint8_t b) {
  uint8_t p = 0;
  for (int i = 0; i < 8; ++i) {
    if (b & 1) p = static_cast<uint8_t>(p ^ a);
    a = xtime(a);
    b = static_cast<uint8_t>(b >> 1);
  }
  return p;
}

// a^254 = a^-1 in GF(2^8) (and 0 ↦ 0, as FIPS-197 §5.1.1 defines).
constexpr uint8_t gf_inverse(uint8_t a) {
  uint8_t result = 1;
  uint8_t base = a;
  for (unsigned e = 254; e != 0; e >>= 1) {
    if (e & 1) result = gf_mul(result, base);
    base = gf_mul(base, base);
  }
  return a == 0 ? 0 : result;
}

constexpr uint8_t rotl8(uint8_t b, int n) { return static_cast<uint8_t>((b << n) | (b >> (8 - n))); }

struct SBox {
  uint8_t v[256] = {};
  constexpr SBox() {
    for (int i = 0; i < 256; ++i) {
      const uint8_t b = gf_inverse(static_cast<uint8_t>(i));
      // Affine transformation: b ⊕ rotl(b,1) ⊕ rotl(b,2) ⊕ rotl(b,3) ⊕ rotl(b,4) ⊕ 0x63.
      v[i] = static_cast<uint8_t>(b ^ rotl8(b, 1) ^ rotl8(b, 2) ^ rotl8(b, 3) ^ rotl8(b, 4) ^ 0x63);
    }
  }
};
constexpr SBox kSBox{};
static_assert(kSBox.v[0x00] == 0x63 && kSBox.v[0x53] == 0xED, "S-box: FIPS-197 Figure 7 entries");

void add_round_key(uint8_t* s, const uint8_t* k) {
  for (int i = 0; i < 16; ++i) s[i] = static_cast<uint8_t>(s[i] ^ k[i]);
}

void sub_bytes(uint8_t* s) {
  for (int i = 0; i < 16; ++i) s[i] = kSBox.v[s[i]];
}

// State byte (row r, column c) is s[r + 4c] (FIPS-197 §3.4); row r rotates left by r.
void shift_rows(uint8_t* s) {
  uint8_t t = s[1];
  s[1] = s[5]; s[5] = s[9]; s[9] = s[13]; s[13] = t;
  t = s[2]; s[2] = s[10]; s[10] = t;
  t = s[6]; s[6] = s[14]; s[14] = t;
  t = s[3];
  s[3] = s[15]; s[15] = s[11]; s[11] = s[7]; s[7] = t;
}

// Each column times {03}x^3 + {01}x^2 + {01}x + {02} (FIPS-197 §5.1.3), with xtime only.
void mix_columns(uint8_t* s) {
  for (int c = 0; c < 4; ++c) {
    uint8_t* col = s + 4 * c;
    const uint8_t a0 = col[0], a1 = col[1], a2 = col[2], a3 = col[3];
    const uint8_t all = static_cast<uint8_t>(a0 ^ a1 ^ a2 ^ a3);
    col[0] = static_cast<uint8_t>(a0 ^ all ^ xtime(static_cast<uint8_t>(a0 ^ a1)));
    col[1] = static_cast<uint8_t>(a1 ^ all ^ xtime(static_cast<uint8_t>(a1 ^ a2)));
    col[2] = static_cast<uint8_t>(a2 ^ all ^ xtime(static_cast<uint8_t>(a2 ^ a3)));
    col[3] = static_cast<uint8_t>(a3 ^ all ^ xtime(static_cast<uint8_t>(a3 ^ a0)));
  }
}

}  // namespace

void Aes128::set_key(const uint8_t key[kAes128KeyLength]) {
  for (size_t i = 0; i < kAes128KeyLength; ++i) round_keys_[i] = key[i];
  uint8_t rcon = 0x01;
  for (size_t i = 4; i < 44; ++i) {
    uint8_t t[4] = {round_keys_[4 * i - 4], round_keys_[4 * i - 3], round_keys_[4 * i - 2], round_keys_[4 * i - 1]};
    if (i % 4 == 0) {
      // RotWord, SubWord, ⊕ Rcon[i/4] (FIPS-197 §5.2).
      const uint8_t first = t[0];
      t[0] = static_cast<uint8_t>(kSBox.v[t[1]] ^ rcon);
      t[1] = kSBox.v[t[2]];
      t[2] = kSBox.v[t[3]];
      t[3] = kSBox.v[first];
      rcon = xtime(rcon);
    }
    for (size_t j = 0; j < 4; ++j) round_keys_[4 * i + j] = static_cast<uint8_t>(round_keys_[4 * i - 16 + j] ^ t[j]);
  }
}

void Aes128::encrypt(const uint8_t in[kAesBlockLength], uint8_t out[kAesBlockLength]) const {
  uint8_t s[16];
  for (int i = 0; i < 16; ++i) s[i] = in[i];
  add_round_key(s, round_keys_);
  for (int round = 1; round < 10; ++round) {
    sub_bytes(s);
    shift_rows(s);
    mix_columns(s);
    add_round_key(s, round_keys_ + 16 * round);
  }
  sub_bytes(s);
  shift_rows(s);
  add_round_key(s, round_keys_ + 160);
  for (int i = 0; i < 16; ++i) out[i] = s[i];
}

void Aes128::clear() {
  volatile uint8_t* p = round_keys_;
  for (size_t i = 0; i < sizeof round_keys_; ++i) p[i] = 0;
}

}  // namespace landloc::security
