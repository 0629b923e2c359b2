#pragma once
// TIM1 (RM0090 section 17) as the ESC pulse generator: edge-aligned up
// counting at TIMxCLK / (PSC + 1), period ARR + 1 ticks, output compare
// channels 1-4 in PWM mode 1 or 2 (or forced) with polarity, gated by CCxE
// and BDTR.MOE; PSC always and ARR/CCRx with ARPE/OCxPE buffered in shadow
// registers loaded at the update event (counter overflow or EGR.UG). CNT
// reads follow time. The far side is told each channel's pulse width and
// period, with the time from which they hold.
// Not modelled (setting them stops the run): down and centre-aligned
// counting, one-pulse mode, UDIS, the repetition counter, slave modes and
// triggers, input capture, complementary outputs, dead time and break,
// interrupts, DMA, and reading the status flags.
#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/rcc.hpp"
#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace tim {
constexpr uint32_t kTim1Base = 0x40010000u;
constexpr uint32_t CR1 = 0x00, CR2 = 0x04, SMCR = 0x08, DIER = 0x0C, SR = 0x10, EGR = 0x14,
                   CCMR1 = 0x18, CCMR2 = 0x1C, CCER = 0x20, CNT = 0x24, PSC = 0x28, ARR = 0x2C,
                   RCR = 0x30, CCR1 = 0x34, BDTR = 0x44, DCR = 0x48, DMAR = 0x4C;
constexpr uint32_t CEN = 1u << 0, ARPE = 1u << 7, UG = 1u << 0, MOE = 1u << 15;
}  // namespace tim

struct PwmOutput {
  int channel;        // 1..4
  bool driven;        // CCxE and MOE with the counter running
  uint64_t period_ps;
  uint64_t high_ps;   // time the pin is high in each period
  uint64_t from_ps;   // when this waveform starts
};

class AdvancedTimer : public Peripheral {
 public:
  AdvancedTimer(const SimClock& clock, const Rcc& rcc);
  std::string_view name() const override { return "TIM1"; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  void advance();
  uint64_t next_event_ps() const;
  PwmOutput output(int channel) const;
  void on_output(std::function<void(const PwmOutput&)> cb) { on_output_ = std::move(cb); }

 private:
  uint64_t tick_ps(uint32_t psc) const;
  uint64_t period_ps() const { return (uint64_t{shadow_arr_} + 1) * tick_ps(shadow_psc_); }
  bool preload_pending() const;
  void update_event(uint64_t at_ps);  // load the shadows, restart the period, report
  void report();
  bool running() const { return (cr1_ & tim::CEN) != 0; }

  const SimClock& clock_;
  const Rcc& rcc_;
  uint32_t cr1_ = 0, ccmr1_ = 0, ccmr2_ = 0, ccer_ = 0, psc_ = 0, arr_ = 0xFFFF, bdtr_ = 0;
  std::array<uint32_t, 4> ccr_{};
  uint32_t shadow_psc_ = 0, shadow_arr_ = 0xFFFF;
  std::array<uint32_t, 4> shadow_ccr_{};
  uint64_t period_start_ps_ = 0;  // CNT was 0 here (with the shadow period)
  uint32_t stopped_cnt_ = 0;
  std::array<PwmOutput, 4> last_{};
  std::function<void(const PwmOutput&)> on_output_;
};

}  // namespace emulators::stm32f4
