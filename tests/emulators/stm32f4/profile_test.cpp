// The profile: blocks attributed to the function that holds them (by the
// image's sized function symbols), names demangled, the rest as one
// "(no function)" row, most first; and the machine's block profile adds
// up to the instructions it executed.
#include "emulators/stm32f4/profile.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "emulators/stm32f4/machine.hpp"
#include "thumb_program.hpp"

namespace {

using emulators::stm32f4::ElfImage;
using emulators::stm32f4::FunctionProfile;
using emulators::stm32f4::profile_by_function;

ElfImage two_functions() {
  ElfImage image;
  // _ZN4lgmd3runEv is lgmd::run(); main is not mangled. 0x08000200 + 0x40 ends
  // main; 0x08000240..0x0800027f is between the two and belongs to neither.
  image.functions = {{"main", 0x08000200u, 0x40u}, {"_ZN4lgmd3runEv", 0x08000280u, 0x100u}};
  return image;
}

TEST(Stm32f4Profile, BlocksGoToTheFunctionThatHoldsThem) {
  const auto p = profile_by_function(two_functions(), {{0x08000200u, 5},
                                                       {0x0800023Eu, 7},     // main's last halfword
                                                       {0x08000240u, 11},    // between: no function
                                                       {0x08000280u, 100},
                                                       {0x0800037Eu, 20},    // run's last halfword
                                                       {0x08000380u, 3},     // past run
                                                       {0x00000010u, 2}});   // boot alias: no symbol
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].name, "lgmd::run()");
  EXPECT_EQ(p[0].address, 0x08000280u);
  EXPECT_EQ(p[0].instructions, 120u);
  EXPECT_EQ(p[1].name, "(no function)");
  EXPECT_EQ(p[1].instructions, 16u);
  EXPECT_EQ(p[2].name, "main");
  EXPECT_EQ(p[2].instructions, 12u);
  const std::string text = emulators::stm32f4::format_profile(p, 2);
  EXPECT_NE(text.find("81.08 %             120  0x08000280  lgmd::run()"), std::string::npos) << text;
  EXPECT_EQ(text.find("main"), std::string::npos) << "rows past the limit were printed:\n" << text;
  EXPECT_NE(text.find("148  total emulated instructions, 3 functions"), std::string::npos) << text;
}

TEST(Stm32f4Profile, WithoutSymbolsEverythingIsOneRow) {
  const auto p = profile_by_function(ElfImage{}, {{0x08000200u, 5}, {0x08000300u, 6}});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].name, "(no function)");
  EXPECT_EQ(p[0].instructions, 11u);
}

// A counted loop: the block profile sums to the instructions executed, and
// is empty unless asked for.
TEST(Stm32f4Profile, TheMachinesBlockProfileSumsToItsInstructions) {
  using namespace stm32f4_test;
  Program p;
  p.label("reset");
  p.movs(0, 100);
  p.label("loop");
  p.subs(0, 1);
  p.bne("loop");
  p.exit_ok();
  p.pool();
  for (const bool on : {true, false}) {
    emulators::stm32f4::MachineConfig config;
    config.profile = on;
    emulators::stm32f4::Machine m(config);
    m.load(p.image());
    ASSERT_EQ(m.run_until_us(1000), emulators::stm32f4::RunState::exited) << m.error();
    const auto& blocks = m.block_profile();
    const uint64_t sum = std::accumulate(blocks.begin(), blocks.end(), uint64_t{0},
                                         [](uint64_t s, const auto& b) { return s + b.second; });
    if (on) {
      EXPECT_EQ(sum, m.instructions());
      EXPECT_GE(sum, 200u);  // the loop's two instructions, 100 times
    } else {
      EXPECT_TRUE(blocks.empty());
    }
  }
}

}  // namespace
