// The image digest the verdict carries: SHA-256 of the file's bytes
// (FIPS 180-2's "abc" example), and a clear error for a missing file.
#include "rig/board/image_digest.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

TEST(ImageDigest, Sha256OfTheFileBytes) {
  const auto path = std::filesystem::temp_directory_path() / "rig_board_image_digest_test.bin";
  {
    std::ofstream f(path, std::ios::binary);
    f << "abc";
  }
  std::string error;
  const auto hex = rig::board::sha256_hex_of_file(path.string(), error);
  std::filesystem::remove(path);
  ASSERT_TRUE(hex) << error;
  EXPECT_EQ(*hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(ImageDigest, AMissingFileIsNamed) {
  std::string error;
  EXPECT_FALSE(rig::board::sha256_hex_of_file("/nonexistent/x.elf", error));
  EXPECT_EQ(error, "board image /nonexistent/x.elf: cannot be read");
}

}  // namespace
