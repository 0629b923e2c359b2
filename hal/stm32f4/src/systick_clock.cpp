#include "hal/stm32f4/systick_clock.hpp"

#include "hal/stm32f4/cpu.hpp"
#include "hal/stm32f4/regs/core.hpp"

namespace hal::stm32f4 {
namespace {
constexpr uint32_t kIcspPendStSet = bit(26);  // SCB ICSR: SysTick pending
constexpr uint8_t kSysTickPriority = 2;       // above the peripherals' handlers
constexpr uint64_t kWfiMarginUs = 20;         // far more than the few cycles from check to WFI
}  // namespace

void SysTickClock::start(uint32_t core_hz, uint32_t tick_hz) {
  core_hz_ = core_hz;
  reload_ = core_hz / tick_hz - 1u;
  if (reload_ > core::kSysTickMaxReload) reload_ = core::kSysTickMaxReload;
  us_per_tick_ = 1'000'000u / tick_hz;
  ms_ = 0;
  using core::SysTickReg;
  volatile uint32_t& shpr3 = reg(core::kScbBase, core::ScbReg::SHPR3);
  shpr3 = (shpr3 & 0x00FFFFFFu) | (uint32_t{kSysTickPriority} << (24 + 8 - core::kNvicPriorityBits));
  reg(core::kSysTickBase, SysTickReg::CTRL) = 0;
  reg(core::kSysTickBase, SysTickReg::LOAD) = reload_;
  reg(core::kSysTickBase, SysTickReg::VAL) = 0;
  reg(core::kSysTickBase, SysTickReg::CTRL) =
      core::systick_ctrl::ENABLE | core::systick_ctrl::TICKINT | core::systick_ctrl::CLKSOURCE_CPU;
}

void SysTickClock::sample(uint64_t& ticks, uint32_t& elapsed) const {
  uint64_t before;
  uint32_t val;
  do {
    before = ms_;
    val = reg(core::kSysTickBase, core::SysTickReg::VAL);
    ticks = ms_;
  } while (before != ticks);
  // The counter wrapped but its interrupt has not run yet (interrupts masked,
  // or read in the few cycles in between): count the pending tick, but only
  // if VAL was read after the wrap. SysTick counts down, so a value read just
  // before the wrap is near zero and one read after it near the reload value.
  const bool pending = (reg(core::kScbBase, core::ScbReg::ICSR) & kIcspPendStSet) != 0;
  if (pending && val > reload_ / 2) ++ticks;
  elapsed = reload_ - (val > reload_ ? reload_ : val);
}

hal::TimeUs SysTickClock::now_us() const {
  uint64_t ticks;
  uint32_t elapsed;
  sample(ticks, elapsed);
  return ticks * us_per_tick_ + uint64_t{elapsed} * us_per_tick_ / (reload_ + 1u);
}

uint64_t SysTickClock::cycles() const {
  uint64_t ticks;
  uint32_t elapsed;
  sample(ticks, elapsed);
  return ticks * (uint64_t{reload_} + 1u) + elapsed;
}

void SysTickClock::sleep_until_us(hal::TimeUs t_us) {
  const uint64_t cycles_per_tick = uint64_t{reload_} + 1u;
  // The first cycle at which now_us() reads t_us or later.
  const uint64_t due_cycle = (t_us * cycles_per_tick + us_per_tick_ - 1u) / us_per_tick_;
  const uint64_t margin_cycles = kWfiMarginUs * cycles_per_tick / us_per_tick_;
  while (idle_ == Idle::wait_for_interrupt) {
    uint64_t ticks;
    uint32_t elapsed;
    sample(ticks, elapsed);
    const uint64_t now_cycle = ticks * cycles_per_tick + elapsed;
    const uint64_t tick_cycle = (ticks + 1u) * cycles_per_tick;
    // Sleep only to a tick that comes no later than the due cycle, and not
    // when that tick is so close that it may fire before the WFI: the core
    // would then sleep to the tick after it.
    if (now_cycle >= due_cycle || tick_cycle > due_cycle || tick_cycle - now_cycle <= margin_cycles) break;
    cpu::wfi();  // that tick, or any other interrupt, wakes it
  }
  while (now_us() < t_us) {
  }
}

}  // namespace hal::stm32f4
