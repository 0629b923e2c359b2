// The board images scripts/board-size.sh builds, run in the emulator:
// board-smoke passes every check (twice, byte-identical, with a line typed
// into USART1 once it listens, echoed through the RXNE interrupt path) and
// board-fault ends in the fault handler with status 70. I2C1 is declared
// absent: the smoke firmware's I2C check expects no bus at all (a timeout, as
// under QEMU), while the I2C model without a device NACKs the address.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "emulators/stm32f4/elf_image.hpp"
#include "emulators/stm32f4/machine.hpp"
#include "emulators/stm32f4/profile.hpp"

namespace {

using namespace emulators::stm32f4;

std::string image(const char* name) {
  const char* env = std::getenv("RIG_BOARD_IMAGES_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : RIG_BOARD_IMAGES_DIR_DEFAULT;
  return dir + "/" + name;
}

struct ImageRun {
  RunState state;
  int status;
  std::string error, out, err, usart1;
  uint64_t instructions, now_ps;
  uint32_t stack_used, stack_size;
};

ImageRun run_image(const std::string& path, bool type_ping) {
  MachineConfig cfg;
  cfg.absent = {"I2C1"};
  Machine m(cfg);
  m.load(read_elf(path));
  ImageRun r{};
  m.on_semihost_output([&](semihost::Stream s, std::string_view t) { (s == semihost::Stream::err ? r.err : r.out) += t; });
  m.usart(1).on_tx([&](const TxByte& b) { r.usart1 += static_cast<char>(b.byte); });
  bool typed = false;
  RunState st = RunState::running;
  // 1 ms quanta, as a lockstep scheduler would grant them; 10 s at most.
  for (uint64_t t_us = 1000; st == RunState::running && t_us <= 10'000'000; t_us += 1000) {
    st = m.run_until_us(t_us);
    if (type_ping && !typed && r.out.find("uart rx: listening") != std::string::npos) {
      static const uint8_t kLine[] = {'p', 'i', 'n', 'g', '\n'};
      m.usart(1).receive(kLine, sizeof kLine);
      typed = true;
    }
  }
  r.state = st;
  r.status = m.exit_status();
  r.error = m.error();
  r.instructions = m.instructions();
  r.now_ps = m.now_ps();
  r.stack_used = m.stack_high_water_bytes();
  r.stack_size = m.stack_bytes();
  return r;
}

TEST(Stm32f4BoardImages, BoardSmokePassesEveryCheckTwiceIdentically) {
  const std::string path = image("board-smoke.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const ImageRun a = run_image(path, true);
  ASSERT_EQ(a.state, RunState::exited) << a.error << "\n" << a.out;
  EXPECT_EQ(a.status, 0) << a.out;
  EXPECT_NE(a.out.find("board-smoke: 0 failure(s)"), std::string::npos) << a.out;
  EXPECT_EQ(a.out.find("FAIL"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("clock: source pll_from_hse, hclk 168000000 Hz, pclk1 42000000 Hz, pclk2 84000000 Hz"),
            std::string::npos) << a.out;
  EXPECT_NE(a.out.find("clock faults: hse_timeouts 0, pll_timeouts 0, switch_timeouts 0"), std::string::npos);
  EXPECT_NE(a.out.find("cycles: counter dwt"), std::string::npos);
  EXPECT_NE(a.out.find("uart rx: 4 byte(s): 'ping'"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("i2c: read without a peripheral model -> timeout"), std::string::npos);
  EXPECT_NE(a.out.find("can: init failures 0, send -> ok"), std::string::npos) << a.out;  // the bxCAN model
  EXPECT_NE(a.out.find("PASS: camera: 32x24 frames fit the pool"), std::string::npos);      // DCMI + DMA2 armed
  EXPECT_NE(a.usart1.find("board-smoke: hello from USART1 (interrupt-driven TX)\r\n"), std::string::npos) << a.usart1;
  EXPECT_NE(a.usart1.find("board-smoke: echo ping\r\n"), std::string::npos) << a.usart1;

  // The linker script's stack symbols were found and the stack was used, not overrun.
  EXPECT_GT(a.stack_size, 0u);
  EXPECT_GT(a.stack_used, 64u);
  EXPECT_LT(a.stack_used, a.stack_size);

  const ImageRun b = run_image(path, true);
  EXPECT_EQ(b.out, a.out);
  EXPECT_EQ(b.usart1, a.usart1);
  EXPECT_EQ(b.instructions, a.instructions);
  EXPECT_EQ(b.now_ps, a.now_ps);
  EXPECT_EQ(b.stack_used, a.stack_used);
}

// A register-file stand-in for the MPU6050 on I2C1 (address 0x68): the first
// byte written sets the register pointer, later ones store and advance it,
// reads return and advance it; DEVICE_RESET leaves PWR_MGMT_1 at 0x40; the
// sample registers change with every transaction so the FC never sees a
// stuck sensor. It records the length of each read transaction.
class ImuRegisters : public I2cBusDevices {
 public:
  std::vector<size_t> read_lengths;
  uint8_t regs[256] = {};
  ImuRegisters() { regs[0x75] = 0x68; }
  bool address(uint8_t a, bool read, uint64_t) override {
    if (a != 0x68) return false;
    reading_ = read;
    first_ = !read;
    count_ = 0;
    ++transactions_;
    return true;
  }
  bool write(uint8_t b, uint64_t) override {
    if (first_) {
      ptr_ = b;
      first_ = false;
      return true;
    }
    regs[ptr_] = (ptr_ == 0x6B && (b & 0x80)) ? 0x40 : b;
    ++ptr_;
    return true;
  }
  uint8_t read(uint64_t) override {
    ++count_;
    const uint8_t reg = ptr_++;
    if (reg >= 0x3B && reg <= 0x48) return static_cast<uint8_t>(transactions_ * 7 + reg);
    return regs[reg];
  }
  void read_acked(bool, uint64_t) override {}
  void stop(uint64_t) override {
    if (reading_) read_lengths.push_back(count_);
    reading_ = false;
  }

 private:
  uint8_t ptr_ = 0;
  bool first_ = false, reading_ = false;
  size_t count_ = 0;
  uint32_t transactions_ = 0;
};

// The port's I2C master driver in the flight image against the I2C1 model:
// the FC identifies, resets and configures the IMU and then reads its
// 14-byte sample bursts.
TEST(Stm32f4BoardImages, FcFirmwareFindsAndReadsItsImuOverI2c1) {
  const std::string path = image("fc-firmware.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  Machine m;
  m.load(read_elf(path));
  ImuRegisters imu;
  m.i2c(1).attach(&imu);
  std::string usart3;
  m.usart(3).on_tx([&](const TxByte& b) { usart3 += static_cast<char>(b.byte); });
  const RunState st = m.run_until_us(400'000);
  ASSERT_EQ(st, RunState::running) << m.error();
  EXPECT_NE(usart3.find("fc: boot imu=ok"), std::string::npos) << usart3;
  EXPECT_EQ(imu.regs[0x6B], 0x01);  // PWR_MGMT_1: PLL with the X gyro, written and read back
  size_t bursts = 0;
  for (size_t n : imu.read_lengths) bursts += n == 14 ? 1 : 0;
  EXPECT_GT(bursts, 10u);
  ASSERT_FALSE(imu.read_lengths.empty());
  EXPECT_EQ(imu.read_lengths.front(), 1u);  // WHO_AM_I first
}

// A register-file stand-in for the OV7670's SCCB on I2C2 (address 0x21):
// PID 0x76, VER 0x73, every register written reads back.
class SccbRegisters : public I2cBusDevices {
 public:
  uint8_t regs[256] = {};
  uint64_t writes = 0;
  SccbRegisters() {
    regs[0x0A] = 0x76;
    regs[0x0B] = 0x73;
  }
  bool address(uint8_t a, bool read, uint64_t) override {
    first_ = !read;
    return a == 0x21;
  }
  bool write(uint8_t b, uint64_t) override {
    if (first_) {
      ptr_ = b;
      first_ = false;
    } else {
      regs[ptr_++] = b;
      ++writes;
    }
    return true;
  }
  uint8_t read(uint64_t) override { return regs[ptr_++]; }
  void read_acked(bool, uint64_t) override {}
  void stop(uint64_t) override {}

 private:
  uint8_t ptr_ = 0;
  bool first_ = false;
};

// The detector image sets the camera up over SCCB (I2C2), arms DCMI + DMA2
// stream 1 for 160x120 YUV422 snapshots and keeps re-arming as it consumes
// frames sent at 30 frames per second (30 ms of pixels, then vertical
// blanking, in which the transfer-complete handler re-arms the next capture).
TEST(Stm32f4BoardImages, LgmdDetectorCapturesFramesThroughDcmiAndDma) {
  const std::string path = image("lgmd-detector.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  Machine m;
  m.load(read_elf(path));
  SccbRegisters sccb;
  m.i2c(2).attach(&sccb);
  uint64_t usart1_bytes = 0;
  m.usart(1).on_tx([&](const TxByte&) { ++usart1_bytes; });
  constexpr uint64_t kFramePs = 33'333'333'333ull;
  constexpr uint64_t kActivePs = 30'000'000'000ull;
  std::vector<uint8_t> frame(160 * 120 * 2);
  RunState st = RunState::running;
  for (int k = 0; k < 45 && st == RunState::running; ++k) {
    for (size_t i = 0; i < frame.size(); ++i) frame[i] = static_cast<uint8_t>(i * 3 + static_cast<size_t>(k) * 11);
    m.dcmi().send_frame(frame, kActivePs);
    st = m.run_until_ps(static_cast<uint64_t>(k + 1) * kFramePs);
  }
  ASSERT_EQ(st, RunState::running) << m.error();
  EXPECT_GT(sccb.writes, 10u);  // the QQVGA YUV table went out
  // 45 frames in 1.5 s; the first ones go by while the camera is set up.
  EXPECT_GE(m.dcmi().stats().frames_captured, 40u) << "missed " << m.dcmi().stats().frames_missed;
  EXPECT_LE(m.dcmi().stats().frames_missed, 5u);
  EXPECT_GT(usart1_bytes, 0u);
}

// The profile of a whole board-smoke run names the image's own functions
// (from its symbol table, demangled) and accounts for every emulated
// instruction: all of them but the fast-forwarded wait loops.
TEST(Stm32f4BoardImages, TheProfileNamesTheImagesFunctions) {
  const std::string path = image("board-smoke.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  MachineConfig cfg;
  cfg.absent = {"I2C1"};
  cfg.profile = true;
  Machine m(cfg);
  const ElfImage elf = read_elf(path);
  EXPECT_GT(elf.functions.size(), 50u);
  m.load(elf);
  RunState st = RunState::running;
  for (uint64_t t_us = 1000; st == RunState::running && t_us <= 10'000'000; t_us += 1000) st = m.run_until_us(t_us);
  ASSERT_EQ(st, RunState::exited) << m.error();
  const auto rows = emulators::stm32f4::profile_by_function(elf, m.block_profile());
  uint64_t sum = 0;
  bool main_seen = false;
  for (const auto& r : rows) {
    sum += r.instructions;
    main_seen = main_seen || r.name == "firmware_main(hal::Board&)";
  }
  EXPECT_EQ(sum, m.instructions() - m.poll_skipped_cycles());
  EXPECT_TRUE(main_seen) << emulators::stm32f4::format_profile(rows, 10);
}

TEST(Stm32f4BoardImages, BoardFaultEndsInTheFaultHandler) {
  const std::string path = image("board-fault.elf");
  ASSERT_TRUE(std::filesystem::exists(path)) << path << ": no such file (run scripts/board-size.sh, or set RIG_BOARD_IMAGES_DIR)";
  const ImageRun r = run_image(path, false);
  ASSERT_EQ(r.state, RunState::exited) << r.error;
  EXPECT_EQ(r.status, 70);
  EXPECT_NE(r.err.find("board: fatal: hard fault, CFSR (0x00010000)"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("still running"), std::string::npos);
}

}  // namespace
