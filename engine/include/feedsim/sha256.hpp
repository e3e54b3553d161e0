// SHA-256 (FIPS 180-4) of byte strings: content hashes that are the same on every machine. Our
// own implementation, no dependencies. Streaming: the digest of a message does not depend on how
// it is split into update() calls.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace feedsim {

// An incremental SHA-256: update() with the message's bytes in order, then hexDigest() once.
class Sha256 {
 public:
  Sha256();  // the hash of the empty message, ready for update()
  // Appends `bytes` to the message. Ignored after hexDigest() (the digest is already final).
  void update(std::string_view bytes);
  // 64 lowercase hex chars of the digest of everything passed to update(). Finalises: call it
  // once; a second call returns the same digest, and update() after it changes nothing.
  std::string hexDigest();

 private:
  void compress(const unsigned char* block);  // folds one 64-byte block into state_

  std::array<std::uint32_t, 8> state_;   // H0..H7
  std::array<unsigned char, 64> buffer_; // bytes of the current, incomplete block
  std::size_t buffered_ = 0;             // bytes used in buffer_, < 64
  std::uint64_t length_ = 0;             // message length so far (bytes)
  std::string digest_;                   // the hex digest once finalised, else empty
};

// SHA-256 of `bytes` as 64 lowercase hex chars.
std::string sha256Hex(std::string_view bytes);

}  // namespace feedsim
