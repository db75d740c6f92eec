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

// One round of SubBytes, ShiftRows and MixColumns as table look-ups on 32-bit columns (the
// standard's §5.1 steps combined; the "T-table" form FIPS-197's authors describe in The Design of
// Rijndael §4.2): column word = row 0 in the top byte. kTe[x] = (02·S[x], 01·S[x], 01·S[x], 03·S[x]);
// rows 1–3 use the same table rotated right by 8, 16, 24 bits. 1 kB of flash, and on the Cortex-M4
// about a quarter of the byte-wise rounds' instructions.
struct TeTable {
  uint32_t v[256] = {};
  constexpr TeTable() {
    for (int i = 0; i < 256; ++i) {
      const uint8_t sb = kSBox.v[i];
      const uint8_t s2 = xtime(sb);
      const uint8_t s3 = static_cast<uint8_t>(s2 ^ sb);
      v[i] = (uint32_t{s2} << 24) | (uint32_t{sb} << 16) | (uint32_t{sb} << 8) | uint32_t{s3};
    }
  }
};
constexpr TeTable kTe{};
static_assert(kTe.v[0x00] == 0xC66363A5u, "T-table: 02·63, 63, 63, 03·63");

constexpr uint32_t ror(uint32_t w, int n) { return (w >> n) | (w << (32 - n)); }
constexpr uint32_t load_be(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
void store_be(uint32_t w, uint8_t* p) {
  p[0] = static_cast<uint8_t>(w >> 24);
  p[1] = static_cast<uint8_t>(w >> 16);
  p[2] = static_cast<uint8_t>(w >> 8);
  p[3] = static_cast<uint8_t>(w);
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
  const uint8_t* rk = round_keys_;
  // State byte (row r, column c) is byte r + 4c (FIPS-197 §3.4): column c is the word at 4c.
  uint32_t s0 = load_be(in) ^ load_be(rk), s1 = load_be(in + 4) ^ load_be(rk + 4);
  uint32_t s2 = load_be(in + 8) ^ load_be(rk + 8), s3 = load_be(in + 12) ^ load_be(rk + 12);
  // ShiftRows takes row r of column c from column c + r: output column c reads rows 0–3 of
  // columns c, c+1, c+2, c+3.
  for (int round = 1; round < 10; ++round) {
    rk += kAesBlockLength;
    const uint32_t t0 = kTe.v[s0 >> 24] ^ ror(kTe.v[(s1 >> 16) & 0xFF], 8) ^ ror(kTe.v[(s2 >> 8) & 0xFF], 16) ^
                        ror(kTe.v[s3 & 0xFF], 24) ^ load_be(rk);
    const uint32_t t1 = kTe.v[s1 >> 24] ^ ror(kTe.v[(s2 >> 16) & 0xFF], 8) ^ ror(kTe.v[(s3 >> 8) & 0xFF], 16) ^
                        ror(kTe.v[s0 & 0xFF], 24) ^ load_be(rk + 4);
    const uint32_t t2 = kTe.v[s2 >> 24] ^ ror(kTe.v[(s3 >> 16) & 0xFF], 8) ^ ror(kTe.v[(s0 >> 8) & 0xFF], 16) ^
                        ror(kTe.v[s1 & 0xFF], 24) ^ load_be(rk + 8);
    const uint32_t t3 = kTe.v[s3 >> 24] ^ ror(kTe.v[(s0 >> 16) & 0xFF], 8) ^ ror(kTe.v[(s1 >> 8) & 0xFF], 16) ^
                        ror(kTe.v[s2 & 0xFF], 24) ^ load_be(rk + 12);
    s0 = t0; s1 = t1; s2 = t2; s3 = t3;
  }
  // The last round has no MixColumns (FIPS-197 §5.1): S-box and ShiftRows alone.
  rk += kAesBlockLength;
  const auto last = [](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    return (uint32_t{kSBox.v[a >> 24]} << 24) | (uint32_t{kSBox.v[(b >> 16) & 0xFF]} << 16) |
           (uint32_t{kSBox.v[(c >> 8) & 0xFF]} << 8) | uint32_t{kSBox.v[d & 0xFF]};
  };
  store_be(last(s0, s1, s2, s3) ^ load_be(rk), out);
  store_be(last(s1, s2, s3, s0) ^ load_be(rk + 4), out + 4);
  store_be(last(s2, s3, s0, s1) ^ load_be(rk + 8), out + 8);
  store_be(last(s3, s0, s1, s2) ^ load_be(rk + 12), out + 12);
}

void Aes128::clear() {
  volatile uint8_t* p = round_keys_;
  for (size_t i = 0; i < sizeof round_keys_; ++i) p[i] = 0;
}

}  // namespace landloc::security
