// Semihosting against the ARM semihosting spec as newlib's rdimon uses it.
#include "emulators/stm32f4/semihosting.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <map>

namespace {

using namespace emulators::stm32f4;

// A flat 64 KiB guest memory at 0x20000000.
class FlatMemory : public GuestMemory {
 public:
  bool read(uint32_t a, void* out, size_t n) override {
    if (a < kBase || a + n > kBase + sizeof mem_) return false;
    std::memcpy(out, mem_ + (a - kBase), n);
    return true;
  }
  bool write(uint32_t a, const void* in, size_t n) override {
    if (a < kBase || a + n > kBase + sizeof mem_) return false;
    std::memcpy(mem_ + (a - kBase), in, n);
    return true;
  }
  void put_words(uint32_t a, std::initializer_list<uint32_t> w) {
    for (uint32_t v : w) {
      write(a, &v, 4);
      a += 4;
    }
  }
  void put_string(uint32_t a, const char* s) { write(a, s, std::strlen(s) + 1); }
  static constexpr uint32_t kBase = 0x20000000u;

 private:
  uint8_t mem_[65536] = {};
};

struct Fixture {
  Semihosting sh;
  FlatMemory mem;
  std::string out, err;
  Fixture() {
    sh.on_output([this](semihost::Stream s, std::string_view t) { (s == semihost::Stream::err ? err : out) += t; });
  }
  uint32_t open(const char* name, uint32_t mode) {
    mem.put_string(0x20001000u, name);
    mem.put_words(0x20000000u, {0x20001000u, mode, static_cast<uint32_t>(std::strlen(name))});
    const SemihostResult r = sh.call(semihost::SYS_OPEN, 0x20000000u, mem, 0);
    EXPECT_TRUE(r.ok) << r.error;
    return r.r0;
  }
};

TEST(Stm32f4Semihosting, ConsoleWritesReachTheirStreams) {
  Fixture f;
  const uint32_t out = f.open(":tt", 4);
  const uint32_t err = f.open(":tt", 8);
  f.mem.put_string(0x20002000u, "hello");
  f.mem.put_words(0x20000100u, {out, 0x20002000u, 5});
  SemihostResult r = f.sh.call(semihost::SYS_WRITE, 0x20000100u, f.mem, 0);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.r0, 0u);  // nothing left unwritten
  f.mem.put_words(0x20000100u, {err, 0x20002000u, 4});
  f.sh.call(semihost::SYS_WRITE, 0x20000100u, f.mem, 0);
  f.sh.call(semihost::SYS_WRITE0, 0x20002000u, f.mem, 0);
  f.sh.call(semihost::SYS_WRITEC, 0x20002004u, f.mem, 0);
  EXPECT_EQ(f.out, "hellohelloo");
  EXPECT_EQ(f.err, "hell");
}

TEST(Stm32f4Semihosting, FeatureFileAnnouncesExtendedExitAndStderr) {
  Fixture f;
  const uint32_t h = f.open(":semihosting-features", 0);
  f.mem.put_words(0x20000100u, {h});
  EXPECT_EQ(f.sh.call(semihost::SYS_FLEN, 0x20000100u, f.mem, 0).r0, 5u);
  f.mem.put_words(0x20000100u, {h, 0x20003000u, 5});
  EXPECT_EQ(f.sh.call(semihost::SYS_READ, 0x20000100u, f.mem, 0).r0, 0u);
  uint8_t got[5];
  f.mem.read(0x20003000u, got, 5);
  EXPECT_EQ(std::memcmp(got, "SHFB\x03", 5), 0);
}

TEST(Stm32f4Semihosting, ConsoleInputIsEndOfFile) {
  Fixture f;
  const uint32_t in = f.open(":tt", 0);
  f.mem.put_words(0x20000100u, {in, 0x20003000u, 16});
  EXPECT_EQ(f.sh.call(semihost::SYS_READ, 0x20000100u, f.mem, 0).r0, 16u);
}

TEST(Stm32f4Semihosting, ExitStatuses) {
  Fixture f;
  f.mem.put_words(0x20000100u, {semihost::kApplicationExit, 7});
  SemihostResult r = f.sh.call(semihost::SYS_EXIT_EXTENDED, 0x20000100u, f.mem, 0);
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.exit_status, 7);
  r = f.sh.call(semihost::SYS_EXIT, semihost::kApplicationExit, f.mem, 0);
  EXPECT_EQ(r.exit_status, 0);
  r = f.sh.call(semihost::SYS_EXIT, 0x20023, f.mem, 0);  // RunTimeErrorUnknown
  EXPECT_EQ(r.exit_status, 1);
}

TEST(Stm32f4Semihosting, ClockIsSimulatedCentiseconds) {
  Fixture f;
  EXPECT_EQ(f.sh.call(semihost::SYS_CLOCK, 0, f.mem, 1'230'000'000'000ull).r0, 123u);
}

TEST(Stm32f4Semihosting, HostFilesAndUnknownOperationsAreRefused) {
  Fixture f;
  f.mem.put_string(0x20001000u, "/etc/passwd");
  f.mem.put_words(0x20000000u, {0x20001000u, 0, 11});
  SemihostResult r = f.sh.call(semihost::SYS_OPEN, 0x20000000u, f.mem, 0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("/etc/passwd"), std::string::npos);
  r = f.sh.call(0x0E /*SYS_REMOVE*/, 0x20000000u, f.mem, 0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("0x0e"), std::string::npos) << r.error;
}

}  // namespace
