// tests/unit/test_sha256.cpp — app/common/sha256.h against the SHA-256 examples of FIPS 180-4
// (NIST's "Example Algorithms" and the 1,000,000 x 'a' message of the NIST test vectors).
#include <gtest/gtest.h>

#include <string>

#include "app/common/sha256.h"

namespace {

TEST(Sha256, EmptyMessage) {
    EXPECT_EQ(app::sha256_hex(""),
              "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, OneBlockMessageAbc) {
    EXPECT_EQ(app::sha256_hex("abc"),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, TwoBlockMessageOf448Bits) {
    EXPECT_EQ(app::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, MessageOf896Bits) {
    EXPECT_EQ(app::sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmn"
                              "hijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
              "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

TEST(Sha256, MillionTimesA) {
    EXPECT_EQ(app::sha256_hex(std::string(1'000'000, 'a')),
              "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Fed in pieces that straddle the 64-byte blocks, the digest is the one of the whole message.
TEST(Sha256, PiecesGiveTheDigestOfTheWhole) {
    std::string message;
    for (int i = 0; i < 1000; ++i) {
        message += static_cast<char>(i * 7 + 3);
    }
    for (const size_t piece : {size_t{1}, size_t{63}, size_t{64}, size_t{65}, size_t{200}}) {
        app::Sha256 hash;
        for (size_t at = 0; at < message.size(); at += piece) {
            hash.update(std::string_view(message).substr(at, piece));
        }
        EXPECT_EQ(hash.hex(), app::sha256_hex(message)) << "pieces of " << piece;
    }
}

}  // namespace
