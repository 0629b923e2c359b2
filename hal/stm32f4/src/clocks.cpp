#include "hal/stm32f4/clocks.hpp"

#include "hal/stm32f4/board_config.hpp"
#include "hal/stm32f4/regs/rcc.hpp"
#include "hal/stm32f4/timing.hpp"

namespace hal::stm32f4 {
namespace {

using rcc::Reg;

bool wait_set(uint32_t mask, uint32_t polls) {
  volatile uint32_t& cr = reg(rcc::kBase, Reg::CR);
  for (uint32_t i = 0; i < polls; ++i) {
    if ((cr & mask) == mask) return true;
  }
  return false;
}

bool wait_sysclk_source(uint32_t sw) {
  volatile uint32_t& cfgr = reg(rcc::kBase, Reg::CFGR);
  for (uint32_t i = 0; i < config::kClockSwitchPolls; ++i) {
    if (((cfgr >> rcc::cfgr::SWS_SHIFT) & 3u) == sw) return true;
  }
  return false;
}

void set_flash_wait_states(uint32_t hclk_hz) {
  using namespace flash::acr;
  volatile uint32_t& acr = reg(flash::kBase, flash::Reg::ACR);
  acr = (acr & ~LATENCY_MASK) | PRFTEN | ICEN | DCEN |
        field(timing::flash_wait_states(hclk_hz), LATENCY_SHIFT, 3);
}

// Tries the PLL from one source; on success SYSCLK runs from it.
bool switch_to_pll(uint32_t source_hz, const timing::PllConfig& cfg, bool from_hse,
                   ClockTree& tree, ClockFaults& faults) {
  const timing::PllResult pll = timing::pll(source_hz, cfg);
  if (!pll.ok) return false;
  volatile uint32_t& cr = reg(rcc::kBase, Reg::CR);
  cr = cr & ~rcc::cr::PLLON;
  reg(rcc::kBase, Reg::PLLCFGR) = pll.pllcfgr | (from_hse ? rcc::pllcfgr::SRC_HSE : 0u);
  cr = cr | rcc::cr::PLLON;
  if (!wait_set(rcc::cr::PLLRDY, config::kPllReadyPolls)) {
    ++faults.pll_timeouts;
    cr = cr & ~rcc::cr::PLLON;
    return false;
  }
  // Wait states before the faster clock; bus dividers before the switch.
  set_flash_wait_states(pll.sysclk_hz);
  volatile uint32_t& cfgr = reg(rcc::kBase, Reg::CFGR);
  cfgr = (cfgr & ~(field_mask(rcc::cfgr::HPRE_SHIFT, 4) | field_mask(rcc::cfgr::PPRE1_SHIFT, 3) |
                   field_mask(rcc::cfgr::PPRE2_SHIFT, 3))) |
         field(timing::ppre_bits(config::kApb1Divider), rcc::cfgr::PPRE1_SHIFT, 3) |
         field(timing::ppre_bits(config::kApb2Divider), rcc::cfgr::PPRE2_SHIFT, 3);
  cfgr = (cfgr & ~field_mask(rcc::cfgr::SW_SHIFT, 2)) | rcc::cfgr::SW_PLL;
  if (!wait_sysclk_source(rcc::cfgr::SW_PLL)) {
    ++faults.switch_timeouts;
    cfgr = cfgr & ~(field_mask(rcc::cfgr::SW_SHIFT, 2) | field_mask(rcc::cfgr::PPRE1_SHIFT, 3) |
                    field_mask(rcc::cfgr::PPRE2_SHIFT, 3));
    cr = cr & ~rcc::cr::PLLON;
    return false;
  }
  tree.source = from_hse ? ClockSource::pll_from_hse : ClockSource::pll_from_hsi;
  tree.sysclk_hz = pll.sysclk_hz;
  tree.hclk_hz = pll.sysclk_hz;
  tree.pclk1_hz = pll.sysclk_hz / config::kApb1Divider;
  tree.pclk2_hz = pll.sysclk_hz / config::kApb2Divider;
  tree.tim_apb1_hz = timing::timer_clock_hz(pll.sysclk_hz, config::kApb1Divider);
  tree.tim_apb2_hz = timing::timer_clock_hz(pll.sysclk_hz, config::kApb2Divider);
  return true;
}

}  // namespace

ClockTree bring_up_clocks(ClockFaults& faults) {
  ClockTree tree;  // HSI 16 MHz, all dividers 1: the reset state
  // Regulator scale 1 for 168 MHz (the reset value on the F407, set anyway).
  reg(rcc::kBase, Reg::APB1ENR) = reg(rcc::kBase, Reg::APB1ENR) | rcc::apb1enr::PWR;
  reg(pwr::kBase, pwr::Reg::CR) = reg(pwr::kBase, pwr::Reg::CR) | pwr::CR_VOS;

  volatile uint32_t& cr = reg(rcc::kBase, Reg::CR);
  cr = cr | rcc::cr::HSEON;
  if (wait_set(rcc::cr::HSERDY, config::kHseReadyPolls)) {
    if (switch_to_pll(config::kHseHz, config::kPllFromHse, true, tree, faults)) return tree;
  } else {
    ++faults.hse_timeouts;
  }
  cr = cr & ~rcc::cr::HSEON;
  if (switch_to_pll(config::kHsiHz, config::kPllFromHsi, false, tree, faults)) return tree;
  set_flash_wait_states(tree.hclk_hz);
  return tree;
}

const char* to_string(ClockSource s) {
  switch (s) {
    case ClockSource::pll_from_hse: return "pll_from_hse";
    case ClockSource::pll_from_hsi: return "pll_from_hsi";
    case ClockSource::hsi: return "hsi";
  }
  return "?";
}

}  // namespace hal::stm32f4
