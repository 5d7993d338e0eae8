// app/common/sha256.h — SHA-256 (FIPS 180-4), fed in pieces: the content hash that identifies a
// capture's mesh and material files (capture.json's "inputs") and a merge's moved frames.
//
// A small implementation of our own: Debian 12 packages no header-only one, and linking libcrypto
// for one function would add a run-time dependency to the binary and the .deb. Tested against the
// FIPS 180-4 / NIST example vectors (tests/unit/test_sha256.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace app {

/// An incremental SHA-256: update() with the bytes in any pieces, then hex() once.
class Sha256 {
  public:
    Sha256();

    /// Adds `bytes` to the message.
    void update(std::string_view bytes);

    /// The digest of everything added, as 64 lower-case hex digits. Ends the hash: call once.
    std::string hex();

  private:
    void compress(const uint8_t* block);

    std::array<uint32_t, 8> state_;
    std::array<uint8_t, 64> block_{};
    size_t block_used_ = 0;
    uint64_t length_bytes_ = 0;
};

/// The SHA-256 of `bytes`, as 64 lower-case hex digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace app
