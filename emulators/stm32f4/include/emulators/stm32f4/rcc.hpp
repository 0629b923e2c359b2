#pragma once
// RCC (RM0090 section 7): the oscillator and PLL ready flags follow their
// enables at once, CFGR.SWS follows SW when the chosen source is ready, and
// the clock tree the image configures gives SYSCLK, HCLK, PCLK1/2 and the
// timer clocks. The peripheral enable registers gate the other models.
// Not modelled: clock security (CSS), the clock interrupts (CIR), MCO
// outputs, PLLI2S, spread spectrum, the backup domain (LSE, RTC), reset
// flags beyond their reset value, and oscillator start-up times.
#include <cstdint>
#include <functional>
#include <string>

#include "emulators/stm32f4/peripheral.hpp"

namespace emulators::stm32f4 {

namespace rcc {
constexpr uint32_t kBase = 0x40023800u;
constexpr uint32_t CR = 0x00, PLLCFGR = 0x04, CFGR = 0x08, CIR = 0x0C, AHB1RSTR = 0x10,
                   AHB2RSTR = 0x14, AHB3RSTR = 0x18, APB1RSTR = 0x20, APB2RSTR = 0x24,
                   AHB1ENR = 0x30, AHB2ENR = 0x34, AHB3ENR = 0x38, APB1ENR = 0x40, APB2ENR = 0x44,
                   AHB1LPENR = 0x50, AHB2LPENR = 0x54, AHB3LPENR = 0x58, APB1LPENR = 0x60,
                   APB2LPENR = 0x64, BDCR = 0x70, CSR = 0x74, SSCGR = 0x80, PLLI2SCFGR = 0x84;
constexpr uint32_t kHsiHz = 16'000'000u;
enum class Bus { ahb1, ahb2, ahb3, apb1, apb2 };
}  // namespace rcc

struct ClockTreeHz {
  uint32_t sysclk = rcc::kHsiHz;
  uint32_t hclk = rcc::kHsiHz;
  uint32_t pclk1 = rcc::kHsiHz;
  uint32_t pclk2 = rcc::kHsiHz;
  uint32_t tim_apb1 = rcc::kHsiHz;
  uint32_t tim_apb2 = rcc::kHsiHz;
};

class Rcc : public Peripheral {
 public:
  // `hse_hz`: the board's crystal (8 MHz on the STM32F4 Discovery).
  explicit Rcc(uint32_t hse_hz);
  void reset();

  std::string_view name() const override { return "RCC"; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  const ClockTreeHz& clocks() const { return clocks_; }
  bool clock_enabled(rcc::Bus bus, uint32_t bit_mask) const;
  // Called after every change of the clock tree (the machine rebases time on HCLK).
  void on_clock_change(std::function<void(const ClockTreeHz&)> cb) { on_change_ = std::move(cb); }

 private:
  void update_ready_flags();
  void update_tree();
  uint32_t pll_hz() const;  // 0 when the PLL configuration is out of range

  uint32_t hse_hz_;
  RegisterBank regs_;
  ClockTreeHz clocks_;
  std::function<void(const ClockTreeHz&)> on_change_;
};

// FLASH interface (RM0090 3.9): ACR (latency, prefetch, caches) is kept;
// programming and erasing (KEYR, CR, OPTKEYR, OPTCR writes) are not modelled.
class FlashInterface : public Peripheral {
 public:
  FlashInterface();
  std::string_view name() const override { return "FLASH interface"; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;
  uint32_t latency_wait_states() const { return regs_.at(0x00) & 7u; }

 private:
  RegisterBank regs_;
};

// PWR (RM0090 5.4): CR.VOS and CSR.VOSRDY (ready at once); the low-power
// modes, PVD and the backup regulator are not modelled.
class Pwr : public Peripheral {
 public:
  Pwr();
  std::string_view name() const override { return "PWR"; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

 private:
  RegisterBank regs_;
};

// Reads and writes of whole words through a RegisterBank (shared by simple models).
bool bank_read(const RegisterBank& bank, uint32_t offset, unsigned size, uint32_t& value, std::string& why);
bool bank_write(RegisterBank& bank, uint32_t offset, unsigned size, uint32_t value, std::string& why);

}  // namespace emulators::stm32f4
