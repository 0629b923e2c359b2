// BoardEndpoint without a firmware build: a file that is not there is named
// with the endpoint; a hand-assembled image's own reset request
// (SYSRESETREQ) is a system reset in the middle of a quantum.
#include "rig/board/board_endpoint.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rig/endpoint/lockstep.hpp"
#include "thumb_program.hpp"

namespace {

TEST(BoardEndpoint, AMissingImageIsNamed) {
  rig::board::BoardEndpointConfig cfg;
  cfg.name = "fc";
  cfg.image_path = "/nonexistent/fc-firmware.elf";
  try {
    rig::board::BoardEndpoint e(cfg);
    FAIL() << "loaded a missing file";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fc: board image /nonexistent/fc-firmware.elf"), std::string::npos) << what;
  }
}

// Says "boot" on semihosting, waits (100 turns of a subtract and a branch:
// about 13 us at the 16 MHz HSI the chip starts on), then writes AIRCR with
// VECTKEY and SYSRESETREQ.
emulators::stm32f4::ElfImage resetting_image() {
  stm32f4_test::Program p;
  p.label("reset");
  p.ldr_const(1, 0x20001000u);
  p.ldr_const(2, 0x746F6F62u);  // "boot"
  p.str(2, 1, 0);
  p.movs(2, '\n');
  p.str(2, 1, 4);  // "\n\0\0\0"
  p.movs(0, 0x04);  // SYS_WRITE0
  p.bkpt_semihost();
  p.ldr_const(2, 100);
  p.label("wait");
  p.subs(2, 1);
  p.bne("wait");
  p.ldr_const(3, 0xE000ED0Cu);  // SCB AIRCR
  p.ldr_const(4, 0x05FA0004u);  // VECTKEY | SYSRESETREQ
  p.str(4, 3, 0);
  p.label("hang");
  p.b("hang");
  return p.image();
}

TEST(BoardEndpoint, AnImagesOwnResetRequestIsASystemResetAndTheTrialGoesOn) {
  rig::board::BoardEndpoint board({"fc", "resetting test image", {}}, resetting_image());
  // 100 us of quanta: a reset every 13 us or so.
  for (uint64_t t = 10; t <= 100; t += 10) {
    const rig::endpoint::QuantumResult q = rig::endpoint::run_until(board, t);
    ASSERT_TRUE(q.ok()) << q.message;
    EXPECT_EQ(q.done.now_us, t);
  }
  const std::string& said = board.stderr_text();
  size_t boots = 0;
  for (size_t at = said.find("boot\n"); at != std::string::npos; at = said.find("boot\n", at + 1)) ++boots;
  EXPECT_GE(board.system_resets(), 6u);
  EXPECT_LE(board.system_resets(), 9u);
  EXPECT_EQ(boots, board.system_resets() + 1u) << said;  // the power-on, then once per reset
  // Each reset restarts the emulator's clock: its time counts from the last one.
  EXPECT_GT(board.power_on_us(), 70u);
  EXPECT_LE(board.power_on_us(), 100u);
  // The emulation figures count every power-on, not only the last: 100 us
  // of a core that never sleeps, at the 16 MHz it starts on (one cycle per
  // instruction), and the last power-on's instructions alone are fewer.
  const rig::board::EmulationStats e = board.emulation_stats();
  EXPECT_EQ(e.simulated_ps, 100'000'000u);
  EXPECT_EQ(e.sleep_cycles, 0u);
  EXPECT_EQ(e.core_hz, 16'000'000u);
  EXPECT_NEAR(static_cast<double>(e.cycles), 1600.0, 2.0 * (board.system_resets() + 1));
  EXPECT_EQ(e.instructions, e.cycles);
  EXPECT_GT(e.instructions, board.machine().instructions() * 5);
  EXPECT_DOUBLE_EQ(e.awake_fraction(), 1.0);
}

}  // namespace
