#include "core/digest.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace tandem {
namespace {

TEST(Sha256, Fips180Vectors) {
  EXPECT_EQ(to_hex(sha256("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(to_hex(sha256("")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(to_hex(sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(to_hex(sha256(std::string(1000000, 'a'))),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  // 55 bytes pad into one block, 56 and 64 into two (values from coreutils' sha256sum).
  EXPECT_EQ(to_hex(sha256(std::string(55, 'a'))), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(to_hex(sha256(std::string(56, 'a'))), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(to_hex(sha256(std::string(64, 'a'))), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST(DigestTrailer, RoundTripAndCorruption) {
  const std::string payload("some\0payload", 12);
  const std::string file = with_digest_trailer(payload);
  EXPECT_EQ(file.size(), payload.size() + kDigestTrailerSize);
  EXPECT_EQ(file.substr(payload.size()), "tandem-sha256:" + to_hex(sha256(payload)) + "\n");
  const auto back = verified_payload(file, "file 'x'");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, payload);

  EXPECT_FALSE(verified_payload(payload, "file 'x'").has_value()) << "no trailer";
  EXPECT_FALSE(verified_payload(file.substr(0, file.size() - 1), "file 'x'").has_value()) << "truncated";
  std::string flipped = file;
  flipped[3] ^= 0x01;
  try {
    verified_payload(flipped, "file 'x'");
    FAIL() << "no UserError";
  } catch (const UserError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("file 'x' is corrupted: payload digest " + to_hex(sha256(flipped.substr(0, 12))) +
                       " does not match the recorded " + to_hex(sha256(payload))),
              std::string::npos)
        << msg;
  }
}

}  // namespace
}  // namespace tandem
