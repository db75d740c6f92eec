// SPDX-License-Identifier: MIT
// AES-128 against FIPS-197 Appendix C.1 and AES-CMAC against the four RFC 4493 §4 vectors
// (also the subkeys of §4 "Subkey Generation").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/security/aes128.hpp"
#include "core/security/cmac.hpp"

namespace landloc::security {
namespace {

std::vector<uint8_t> hex(const std::string& s) {
  std::vector<uint8_t> out;
  for (size_t i = 0; i + 1 < s.size(); i += 2) out.push_back(static_cast<uint8_t>(std::stoi(s.substr(i, 2), nullptr, 16)));
  return out;
}

TEST(Aes128, Fips197AppendixC1) {
  const auto key = hex("000102030405060708090a0b0c0d0e0f");
  const auto plain = hex("00112233445566778899aabbccddeeff");
  Aes128 aes;
  aes.set_key(key.data());
  uint8_t out[16];
  aes.encrypt(plain.data(), out);
  EXPECT_EQ(std::vector<uint8_t>(out, out + 16), hex("69c4e0d86a7b0430d8cdb78070b4c55a"));
  aes.encrypt(out, out);  // in place
  EXPECT_NE(std::vector<uint8_t>(out, out + 16), hex("69c4e0d86a7b0430d8cdb78070b4c55a"));
}

TEST(Aes128, Fips197AppendixBVector) {
  const auto key = hex("2b7e151628aed2a6abf7158809cf4f3c");
  const auto plain = hex("3243f6a8885a308d313198a2e0370734");
  Aes128 aes;
  aes.set_key(key.data());
  uint8_t out[16];
  aes.encrypt(plain.data(), out);
  EXPECT_EQ(std::vector<uint8_t>(out, out + 16), hex("3925841d02dc09fbdc118597196a0b32"));
}

const char* const kRfcKey = "2b7e151628aed2a6abf7158809cf4f3c";
const char* const kRfcMessage =
    "6bc1bee22e409f96e93d7e117393172aae2d8a571e03ac9c9eb76fac45af8e5130c81c46a35ce411e5fbc1191a0a52ef"
    "f69f2445df4f9b17ad2b417be66c3710";

struct RfcCase {
  size_t length;
  const char* mac;
};

TEST(Cmac, Rfc4493Examples) {
  const RfcCase cases[] = {{0, "bb1d6929e95937287fa37d129b756746"},
                           {16, "070a16b46b4d4144f79bdd9dd04a287c"},
                           {40, "dfa66747de9ae63030ca32611497c827"},
                           {64, "51f0bebf7e3b9d92fc49741779363cfe"}};
  const auto key = hex(kRfcKey);
  const auto message = hex(kRfcMessage);
  ASSERT_EQ(message.size(), 64u);
  Cmac cmac;
  EXPECT_FALSE(cmac.has_key());
  cmac.set_key(key.data());
  EXPECT_TRUE(cmac.has_key());
  for (const RfcCase& c : cases) {
    uint8_t tag[16];
    cmac.compute(c.length == 0 ? nullptr : message.data(), c.length, tag);
    EXPECT_EQ(std::vector<uint8_t>(tag, tag + 16), hex(c.mac)) << "Mlen " << c.length;
    const auto expected = hex(c.mac);
    EXPECT_TRUE(cmac.verify(message.data(), c.length, expected.data(), 8));
    EXPECT_TRUE(cmac.verify(message.data(), c.length, expected.data(), 16));
  }
}

TEST(Cmac, Rfc4493SubkeysThroughOneBlockMessages) {
  // K1 and K2 (RFC 4493 §4) enter only the last block: a complete block is masked with K1, a
  // partial one with K2. AES(K, M ⊕ K1) for M = 0 must equal the MAC of the all-zero block.
  const auto key = hex(kRfcKey);
  const auto k1 = hex("fbeed618357133667c85e08f7236a8de");
  Cmac cmac;
  cmac.set_key(key.data());
  Aes128 aes;
  aes.set_key(key.data());
  uint8_t zero[16] = {};
  uint8_t tag[16], direct[16];
  cmac.compute(zero, 16, tag);
  aes.encrypt(k1.data(), direct);
  EXPECT_EQ(std::vector<uint8_t>(tag, tag + 16), std::vector<uint8_t>(direct, direct + 16));
  // Empty message: the block 0x80 0…0 masked with K2.
  auto k2 = hex("f7ddac306ae266ccf90bc11ee46d513b");
  k2[0] ^= 0x80;
  cmac.compute(nullptr, 0, tag);
  aes.encrypt(k2.data(), direct);
  EXPECT_EQ(std::vector<uint8_t>(tag, tag + 16), std::vector<uint8_t>(direct, direct + 16));
}

TEST(Cmac, VerifyRejectsAnyAlteredByteAndBadLengths) {
  const auto key = hex(kRfcKey);
  const auto message = hex(kRfcMessage);
  Cmac cmac;
  cmac.set_key(key.data());
  uint8_t tag[16];
  cmac.compute(message.data(), 40, tag);
  for (size_t i = 0; i < 8; ++i) {
    uint8_t t[16];
    std::copy(tag, tag + 16, t);
    t[i] ^= 0x01;
    EXPECT_FALSE(cmac.verify(message.data(), 40, t, 8)) << i;
  }
  auto altered = message;
  altered[39] ^= 0x40;
  EXPECT_FALSE(cmac.verify(altered.data(), 40, tag, 8));
  EXPECT_FALSE(cmac.verify(message.data(), 39, tag, 8));
  EXPECT_FALSE(cmac.verify(message.data(), 40, tag, 0));
  EXPECT_FALSE(cmac.verify(message.data(), 40, tag, 17));
  EXPECT_FALSE(cmac.verify(message.data(), 40, nullptr, 8));
  cmac.clear();
  EXPECT_FALSE(cmac.has_key());
}

}  // namespace
}  // namespace landloc::security
