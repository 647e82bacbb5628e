#include "base/sha256.h"

#include <gtest/gtest.h>

namespace valvemap {
namespace {

// FIPS 180-2 test vectors (Appendix B.1 and the empty message).
TEST(Sha256, MatchesFipsVectors) {
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, OfBundledDataFileMatchesItsSourceRecord) {
  // SOURCE.md of the Linköping data states the checksum of actuator.mat.
  const Expected<std::string> hash =
      Sha256HexOfFile(std::string(VALVEMAP_SOURCE_DIR) + "/data/external/hydraulic-actuator-sjoberg/actuator.mat");
  ASSERT_TRUE(hash.has_value()) << hash.error().message;
  EXPECT_EQ(*hash, "35d1f95176afd856eb4fe0e2f87e3dff39657db8e6fcf7c531078c8f4eb571e4");
}

TEST(Sha256, MissingFileIsBadInput) {
  const Expected<std::string> hash = Sha256HexOfFile("/nonexistent/file.csv");
  ASSERT_FALSE(hash.has_value());
  EXPECT_EQ(hash.error().kind, Error::Kind::kBadInput);
  EXPECT_EQ(hash.error().message, "cannot open /nonexistent/file.csv: No such file or directory");
}

}  // namespace
}  // namespace valvemap
