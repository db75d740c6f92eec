// SPDX-License-Identifier: MIT
// AES-128 and AES-CMAC on the MCU and on the host: the FIPS-197 Appendix C.1 vector, the four
// RFC 4493 §4 examples, and an authenticated USL frame sealed, opened, replayed, forged and
// truncated (core/uwb/frame_auth.hpp). Each line prints the bytes or the verdict; each check
// compares them with the published value.
#include <cstdint>
#include <cstring>

#include "core/security/aes128.hpp"
#include "core/security/cmac.hpp"
#include "core/uwb/frame_auth.hpp"
#include "ports/cortex-m4/runtime/report.hpp"

using landloc::mcu::Report;
using namespace landloc::security;
using namespace landloc::uwb;

namespace {

const uint8_t kRfcKey[16] = {0x2b, 0x7e, 0x15, 0x16, 0x28, 0xae, 0xd2, 0xa6, 0xab, 0xf7, 0x15, 0x88, 0x09, 0xcf, 0x4f, 0x3c};
const uint8_t kRfcMessage[64] = {
    0x6b, 0xc1, 0xbe, 0xe2, 0x2e, 0x40, 0x9f, 0x96, 0xe9, 0x3d, 0x7e, 0x11, 0x73, 0x93, 0x17, 0x2a,
    0xae, 0x2d, 0x8a, 0x57, 0x1e, 0x03, 0xac, 0x9c, 0x9e, 0xb7, 0x6f, 0xac, 0x45, 0xaf, 0x8e, 0x51,
    0x30, 0xc8, 0x1c, 0x46, 0xa3, 0x5c, 0xe4, 0x11, 0xe5, 0xfb, 0xc1, 0x19, 0x1a, 0x0a, 0x52, 0xef,
    0xf6, 0x9f, 0x24, 0x45, 0xdf, 0x4f, 0x9b, 0x17, 0xad, 0x2b, 0x41, 0x7b, 0xe6, 0x6c, 0x37, 0x10};
const uint8_t kRfcMacs[4][16] = {
    {0xbb, 0x1d, 0x69, 0x29, 0xe9, 0x59, 0x37, 0x28, 0x7f, 0xa3, 0x7d, 0x12, 0x9b, 0x75, 0x67, 0x46},
    {0x07, 0x0a, 0x16, 0xb4, 0x6b, 0x4d, 0x41, 0x44, 0xf7, 0x9b, 0xdd, 0x9d, 0xd0, 0x4a, 0x28, 0x7c},
    {0xdf, 0xa6, 0x67, 0x47, 0xde, 0x9a, 0xe6, 0x30, 0x30, 0xca, 0x32, 0x61, 0x14, 0x97, 0xc8, 0x27},
    {0x51, 0xf0, 0xbe, 0xbf, 0x7e, 0x3b, 0x9d, 0x92, 0xfc, 0x49, 0x74, 0x17, 0x79, 0x36, 0x3c, 0xfe}};
const size_t kRfcLengths[4] = {0, 16, 40, 64};

void bytes_line(Report& r, const char* name, const uint8_t* b, size_t n) {
  r.s(name);
  for (size_t i = 0; i < n; ++i) r.u(b[i]);
  r.end();
}

void aes_vector(Report& r) {
  uint8_t key[16], plain[16];
  for (int i = 0; i < 16; ++i) {
    key[i] = static_cast<uint8_t>(i);
    plain[i] = static_cast<uint8_t>(0x11 * i);
  }
  const uint8_t expected[16] = {0x69, 0xc4, 0xe0, 0xd8, 0x6a, 0x7b, 0x04, 0x30,
                                0xd8, 0xcd, 0xb7, 0x80, 0x70, 0xb4, 0xc5, 0x5a};
  Aes128 aes;
  aes.set_key(key);
  uint8_t out[16];
  aes.encrypt(plain, out);
  bytes_line(r, "fips197_c1", out, 16);
  r.check(std::memcmp(out, expected, 16) == 0, "AES-128 FIPS-197 C.1");
}

void cmac_vectors(Report& r) {
  Cmac cmac;
  cmac.set_key(kRfcKey);
  for (int k = 0; k < 4; ++k) {
    uint8_t tag[16];
    cmac.compute(kRfcMessage, kRfcLengths[k], tag);
    r.s("rfc4493_len").u(kRfcLengths[k]);
    for (uint8_t b : tag) r.u(b);
    r.end();
    r.check(std::memcmp(tag, kRfcMacs[k], 16) == 0, "AES-CMAC RFC 4493 example");
  }
}

void frame_verdicts(Report& r) {
  FrameAuth tx, rx, forger;
  tx.set_key(kRfcKey, 2);
  rx.set_key(kRfcKey, 0);
  uint8_t other[16] = {};
  forger.set_key(other, 2);
  Frame f;
  f.src = 1;
  f.dst = 12;
  f.type = FrameType::RangeInitCoords;
  f.payload_length = 8;
  for (uint8_t i = 0; i < 8; ++i) f.payload[i] = static_cast<uint8_t>(3 * i + 1);
  uint8_t wire[kMaxFrameLength + 2] = {};
  const size_t n = tx.seal(f, wire, kMaxFrameLength);
  bytes_line(r, "sealed_poll", wire, n);
  Frame out;
  const OpenResult ok = rx.open(wire, n + kFcsLength, &out);
  const OpenResult replay = rx.open(wire, n + kFcsLength, &out);
  uint8_t forged[kMaxFrameLength + 2] = {};
  const size_t nf = forger.seal(f, forged, kMaxFrameLength);
  const OpenResult bad = rx.open(forged, nf + kFcsLength, &out);
  const OpenResult cut = rx.open(wire, kHeaderLength + 5 + kFcsLength, &out);
  r.s("verdicts").u(static_cast<uint8_t>(ok.status)).u(static_cast<uint8_t>(replay.reject)).u(static_cast<uint8_t>(bad.reject))
      .u(static_cast<uint8_t>(cut.reject)).end();
  r.check(ok.status == OpenStatus::Ok && out.payload_length == 8, "genuine frame accepted");
  r.check(replay.status == OpenStatus::Rejected && replay.reject == AuthReject::Replay, "replay rejected");
  r.check(bad.status == OpenStatus::Rejected && bad.reject == AuthReject::BadMac, "forgery rejected");
  r.check(cut.status == OpenStatus::Rejected && cut.reject == AuthReject::Truncated, "truncated frame rejected");
}

}  // namespace

int landloc_run_checks(Report& r) {
  aes_vector(r);
  cmac_vectors(r);
  frame_verdicts(r);
  return r.failures() == 0 ? 0 : 1;
}
