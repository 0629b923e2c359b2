// The board's pin-out and parameter table: no pin serves two peripherals,
// and every configured rate is reachable on both clock trees the port can
// end up with (168 MHz from the PLL, or the 16 MHz HSI fallback).
#include "hal/stm32f4/board_config.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hal/gpio.hpp"
#include "hal/stm32f4/timing.hpp"

namespace cfg = hal::stm32f4::config;
namespace t = hal::stm32f4::timing;

namespace {

struct Use {
  cfg::PinId pin;
  std::string who;
};

std::vector<Use> wired_pins() {
  std::vector<Use> uses;
  for (int i = 0; i < 6; ++i) {
    if (!cfg::kUsart[i].wired) continue;
    uses.push_back({cfg::kUsart[i].tx, "USART" + std::to_string(i + 1) + " TX"});
    uses.push_back({cfg::kUsart[i].rx, "USART" + std::to_string(i + 1) + " RX"});
  }
  for (int i = 0; i < 3; ++i) {
    if (!cfg::kI2c[i].wired) continue;
    uses.push_back({cfg::kI2c[i].scl, "I2C" + std::to_string(i + 1) + " SCL"});
    uses.push_back({cfg::kI2c[i].sda, "I2C" + std::to_string(i + 1) + " SDA"});
  }
  for (int i = 0; i < 3; ++i) {
    const cfg::SpiPins& s = cfg::kSpi[i];
    if (!s.wired) continue;
    const std::string n = "SPI" + std::to_string(i + 1);
    uses.push_back({s.sck, n + " SCK"});
    uses.push_back({s.miso, n + " MISO"});
    uses.push_back({s.mosi, n + " MOSI"});
    for (int c = 0; c < s.cs_count; ++c) uses.push_back({s.cs[c], n + " CS" + std::to_string(c)});
  }
  for (int c = 0; c < 4; ++c) uses.push_back({cfg::kPwmPins[c], "TIM1 CH" + std::to_string(c + 1)});
  uses.push_back({cfg::kCan1Rx, "CAN1 RX"});
  uses.push_back({cfg::kCan1Tx, "CAN1 TX"});
  for (int d = 0; d < 11; ++d) uses.push_back({cfg::kDcmiPins[d], "DCMI " + std::to_string(d)});
  uses.push_back({cfg::kCameraXclk, "MCO1 XCLK"});
  for (int g = 0; g < static_cast<int>(hal::Pin::count); ++g)
    uses.push_back({cfg::kGpio[g].id, "GPIO " + std::to_string(g)});
  return uses;
}

}  // namespace

TEST(Stm32f4BoardConfig, NoPinServesTwoPeripherals) {
  std::vector<std::string> owner(5 * 16);
  for (const Use& u : wired_pins()) {
    ASSERT_LT(u.pin.port, 5) << u.who << ": the LQFP100 package has ports A..E";
    ASSERT_LT(u.pin.pin, 16) << u.who;
    const int key = u.pin.port * 16 + u.pin.pin;
    EXPECT_TRUE(owner[key].empty()) << "P" << char('A' + u.pin.port) << int(u.pin.pin)
                                    << " is both " << owner[key] << " and " << u.who;
    owner[key] = u.who;
  }
}

TEST(Stm32f4BoardConfig, HalPinTableCoversEveryPin) {
  EXPECT_EQ(sizeof(cfg::kGpio) / sizeof(cfg::kGpio[0]), static_cast<size_t>(hal::Pin::count));
}

TEST(Stm32f4BoardConfig, RatesReachableOnPllAndHsiClocks) {
  struct Tree {
    uint32_t pclk1, pclk2, tim_apb2;
  };
  const Tree pll{168'000'000 / cfg::kApb1Divider, 168'000'000 / cfg::kApb2Divider,
                 t::timer_clock_hz(168'000'000, cfg::kApb2Divider)};
  const Tree hsi{16'000'000, 16'000'000, 16'000'000};
  for (const Tree& tree : {pll, hsi}) {
    for (int i = 0; i < 6; ++i) {
      if (!cfg::kUsart[i].wired) continue;
      const uint32_t pclk = (i == 0 || i == 5) ? tree.pclk2 : tree.pclk1;
      EXPECT_TRUE(t::usart_baud(pclk, cfg::kUsart[i].baud).ok) << "USART" << i + 1 << " at " << pclk;
    }
    for (int i = 0; i < 3; ++i) {
      if (cfg::kI2c[i].wired) {
        EXPECT_TRUE(t::i2c_timing(tree.pclk1, cfg::kI2c[i].scl_hz).ok) << "I2C" << i + 1;
      }
    }
    EXPECT_TRUE(t::can_timing(tree.pclk1, cfg::kCanBitrate).ok) << tree.pclk1;
    EXPECT_TRUE(t::pwm_timing(tree.tim_apb2, cfg::kPwmDefaultRateHz).ok) << tree.tim_apb2;
    EXPECT_TRUE(t::spi_prescaler(tree.pclk2, cfg::kSpi[0].max_hz).ok);
  }
  EXPECT_LE(cfg::kPwmIdlePulseUs, t::pwm_timing(168'000'000, cfg::kPwmDefaultRateHz).period_us);
}
