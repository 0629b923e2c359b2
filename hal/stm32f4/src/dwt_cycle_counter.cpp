#include "hal/stm32f4/dwt_cycle_counter.hpp"

#include "hal/stm32f4/regs/core.hpp"

namespace hal::stm32f4 {

bool DwtCycleCounter::start(uint32_t core_hz) {
  core_hz_ = core_hz;
  reg_at(core::kDemcr) = reg_at(core::kDemcr) | core::kDemcrTrcena;
  reg(core::kDwtBase, core::DwtReg::LAR) = core::kDwtLarUnlock;
  volatile uint32_t& ctrl = reg(core::kDwtBase, core::DwtReg::CTRL);
  present_ = false;
  if ((ctrl & core::dwt_ctrl::NOCYCCNT) != 0) return false;
  volatile uint32_t& cyccnt = reg(core::kDwtBase, core::DwtReg::CYCCNT);
  cyccnt = 0;
  ctrl = ctrl | core::dwt_ctrl::CYCCNTENA;
  const uint32_t first = cyccnt;
  for (int i = 0; i < 8; ++i) asm volatile("nop");
  present_ = cyccnt != first;
  return present_;
}

uint32_t DwtCycleCounter::cycles() const {
  if (present_) return reg(core::kDwtBase, core::DwtReg::CYCCNT);
  return static_cast<uint32_t>(fallback_.cycles());
}

}  // namespace hal::stm32f4
