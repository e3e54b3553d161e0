// Tests for feedsim/sha256.hpp: the FIPS 180-2 example vectors, lengths around the padding
// boundaries (references from coreutils sha256sum), high bytes, and streaming over many splits.
#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "feedsim/sha256.hpp"

namespace {

using feedsim::Sha256;
using feedsim::sha256Hex;

const std::string kTwoBlock = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";  // 448 bits

// Digest of `message` fed to update() in pieces of the given sizes, cycled until it is used up.
std::string streamed(const std::string& message, const std::vector<std::size_t>& pieces) {
  Sha256 h;
  std::size_t at = 0;
  for (std::size_t k = 0; at < message.size(); ++k) {
    const std::size_t n = pieces[k % pieces.size()];
    h.update(std::string_view(message).substr(at, n));
    at += n;
  }
  return h.hexDigest();
}

TEST(Sha256, FipsExamples) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex(kTwoBlock), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// n times 'a'; references from `head -c n /dev/zero | tr '\0' a | sha256sum`.
TEST(Sha256, LengthsAroundPaddingBoundaries) {
  const struct {
    std::size_t n;
    const char* hex;
  } cases[] = {
      {55, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"},
      {56, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"},
      {63, "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34"},
      {64, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"},
      {65, "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0"},
      {119, "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb"},
      {120, "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c"},
  };
  for (const auto& c : cases) EXPECT_EQ(sha256Hex(std::string(c.n, 'a')), c.hex) << c.n << " bytes";
}

// Bytes >= 0x80 and NULs are message bytes like any other (no sign extension, no C strings).
TEST(Sha256, HighBytesAndNuls) {
  std::string all;
  for (int b = 0; b < 256; ++b) all.push_back(static_cast<char>(b));
  EXPECT_EQ(sha256Hex(all), "40aff2e9d2d8922e47afd4648e6967497158785fbd1da870e7110266bf944880");
  EXPECT_EQ(sha256Hex(std::string("\xff\x80\x00\xfe", 4)),
            "eadfaeb12caa89eba3075f360d3d47938bd2fa6863a01e86bbb3b61b92086ce5");
}

TEST(Sha256, StreamingMatchesOneShotForAnySplit) {
  std::vector<std::string> messages = {"", "abc", kTwoBlock, std::string(1000, 'a')};
  for (std::size_t n : {55, 56, 63, 64, 65, 119, 120, 129, 300}) {
    std::string m;
    for (std::size_t i = 0; i < n; ++i) m.push_back(static_cast<char>((i * 37 + 11) % 256));
    messages.push_back(m);
  }
  const std::vector<std::vector<std::size_t>> splits = {
      {1}, {63, 1, 64}, {64}, {63}, {65}, {1, 63}, {0, 5, 0, 128}, {7, 13, 200}, {1000000},
  };
  for (const auto& m : messages) {
    const std::string want = sha256Hex(m);
    for (const auto& s : splits) {
      std::string pattern;
      for (std::size_t n : s) pattern += std::to_string(n) + " ";
      EXPECT_EQ(streamed(m, s), want) << m.size() << " bytes in pieces " << pattern;
    }
  }
  // The million 'a' in 1-byte updates against the FIPS digest itself.
  Sha256 h;
  for (int i = 0; i < 1000000; ++i) h.update("a");
  EXPECT_EQ(h.hexDigest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, EmptyUpdatesChangeNothing) {
  Sha256 h;
  h.update("");
  h.update("ab");
  h.update("");
  h.update("c");
  EXPECT_EQ(h.hexDigest(), sha256Hex("abc"));
}

TEST(Sha256, HexDigestFinalisesOnce) {
  Sha256 h;
  h.update("abc");
  const std::string first = h.hexDigest();
  EXPECT_EQ(first, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(h.hexDigest(), first);
  h.update("more");  // ignored: the digest is final
  EXPECT_EQ(h.hexDigest(), first);
}

TEST(Sha256, FreshObjectIsTheEmptyMessage) {
  Sha256 h;
  EXPECT_EQ(h.hexDigest(), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

}  // namespace
