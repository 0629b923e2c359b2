// The ELF reader: PT_LOAD segments at their physical (load) addresses.
#include "emulators/stm32f4/elf_image.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

namespace {

using emulators::stm32f4::parse_elf;

void put16(std::vector<uint8_t>& f, size_t at, uint16_t v) { std::memcpy(&f[at], &v, 2); }
void put32(std::vector<uint8_t>& f, size_t at, uint32_t v) { std::memcpy(&f[at], &v, 4); }

// An ELF32 ARM executable with one PT_LOAD of 8 file bytes, 16 memory bytes,
// virtual address 0x20000000 and load address 0x08004000 (like .data).
std::vector<uint8_t> tiny_elf() {
  std::vector<uint8_t> f(52 + 32 + 8, 0);
  std::memcpy(f.data(), "\x7f" "ELF", 4);
  f[4] = 1;  // ELFCLASS32
  f[5] = 1;  // little-endian
  put16(f, 16, 2);   // ET_EXEC
  put16(f, 18, 40);  // EM_ARM
  put32(f, 24, 0x08000101u);
  put32(f, 28, 52);  // e_phoff
  put16(f, 42, 32);  // e_phentsize
  put16(f, 44, 1);   // e_phnum
  const size_t ph = 52;
  put32(f, ph + 0, 1);  // PT_LOAD
  put32(f, ph + 4, 84);
  put32(f, ph + 8, 0x20000000u);
  put32(f, ph + 12, 0x08004000u);
  put32(f, ph + 16, 8);
  put32(f, ph + 20, 16);
  for (int i = 0; i < 8; ++i) f[84 + static_cast<size_t>(i)] = static_cast<uint8_t>(i + 1);
  return f;
}

TEST(Stm32f4ElfImage, SegmentsGoToTheirLoadAddress) {
  const auto img = parse_elf(tiny_elf(), "tiny.elf");
  EXPECT_EQ(img.entry, 0x08000101u);
  ASSERT_EQ(img.segments.size(), 1u);
  EXPECT_EQ(img.segments[0].load_address, 0x08004000u);
  EXPECT_EQ(img.segments[0].memory_bytes, 16u);
  ASSERT_EQ(img.segments[0].bytes.size(), 8u);
  EXPECT_EQ(img.segments[0].bytes[7], 8);
}

TEST(Stm32f4ElfImage, BadFilesAreNamedWithTheReason) {
  try {
    parse_elf({1, 2, 3}, "junk.bin");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.bin: not an ELF file"), std::string::npos);
  }
  auto f = tiny_elf();
  put16(f, 18, 62);  // x86-64
  EXPECT_THROW(parse_elf(f, "x86.elf"), std::runtime_error);
  f = tiny_elf();
  put32(f, 52 + 16, 4096);  // file part past the end
  EXPECT_THROW(parse_elf(f, "short.elf"), std::runtime_error);
}

}  // namespace
