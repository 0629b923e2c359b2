#include "emulators/stm32f4/rcc.hpp"

namespace emulators::stm32f4 {

namespace {
constexpr uint32_t HSION = 1u << 0, HSIRDY = 1u << 1, HSEON = 1u << 16, HSERDY = 1u << 17,
                   HSEBYP = 1u << 18, PLLON = 1u << 24, PLLRDY = 1u << 25;
constexpr uint32_t kHsiTrim = 0xF8u;
constexpr uint32_t kPllSrcHse = 1u << 22;
constexpr uint32_t kCsrRmvf = 1u << 24;
constexpr uint32_t kCsrResetFlags = 0xFE000000u;

std::vector<RegisterSpec> rcc_registers() {
  using namespace rcc;
  return {
      // offset, name, reset, writable, modelled
      {CR, "RCC_CR", 0x00000083u, HSION | kHsiTrim | HSEON | HSEBYP | (1u << 19) | PLLON | (1u << 26),
       HSION | kHsiTrim | HSEON | HSEBYP | PLLON},
      {PLLCFGR, "RCC_PLLCFGR", 0x24003010u, 0x0F437FFFu, 0x0F437FFFu},
      {CFGR, "RCC_CFGR", 0x00000000u, 0xFFFFFFF3u, 0x0000FCF3u},
      {CIR, "RCC_CIR", 0x00000000u, 0x00BF3F00u, 0},
      {AHB1RSTR, "RCC_AHB1RSTR", 0, 0x22E011FFu, 0},
      {AHB2RSTR, "RCC_AHB2RSTR", 0, 0x000000F1u, 0},
      {AHB3RSTR, "RCC_AHB3RSTR", 0, 0x00000001u, 0},
      {APB1RSTR, "RCC_APB1RSTR", 0, 0x36FEC9FFu, 0},
      {APB2RSTR, "RCC_APB2RSTR", 0, 0x00075933u, 0},
      // Enables gate the models that check them; all enable bits are kept.
      {AHB1ENR, "RCC_AHB1ENR", 0x00100000u, 0x7E7411FFu, 0x7E7411FFu},
      {AHB2ENR, "RCC_AHB2ENR", 0, 0x000000F1u, 0x000000F1u},
      {AHB3ENR, "RCC_AHB3ENR", 0, 0x00000001u, 0x00000001u},
      {APB1ENR, "RCC_APB1ENR", 0, 0x36FEC9FFu, 0x36FEC9FFu},
      {APB2ENR, "RCC_APB2ENR", 0, 0x00075F33u, 0x00075F33u},
      // Sleep-mode enables are kept; the model's clocks do not stop in sleep.
      {AHB1LPENR, "RCC_AHB1LPENR", 0x7E6791FFu, 0x7E6791FFu, 0x7E6791FFu},
      {AHB2LPENR, "RCC_AHB2LPENR", 0x000000F1u, 0x000000F1u, 0x000000F1u},
      {AHB3LPENR, "RCC_AHB3LPENR", 0x00000001u, 0x00000001u, 0x00000001u},
      {APB1LPENR, "RCC_APB1LPENR", 0x36FEC9FFu, 0x36FEC9FFu, 0x36FEC9FFu},
      {APB2LPENR, "RCC_APB2LPENR", 0x00075F33u, 0x00075F33u, 0x00075F33u},
      {BDCR, "RCC_BDCR", 0, 0x00018305u, 0},
      {CSR, "RCC_CSR", 0x0E000000u, kCsrRmvf | 1u, kCsrRmvf},
      {SSCGR, "RCC_SSCGR", 0, 0xCFFFFFFFu, 0},
      {PLLI2SCFGR, "RCC_PLLI2SCFGR", 0x20003000u, 0x70007FC0u, 0x70007FC0u},
  };
}

uint32_t ahb_divider(uint32_t hpre) {
  static constexpr uint32_t kDiv[8] = {2, 4, 8, 16, 64, 128, 256, 512};
  return (hpre & 8u) ? kDiv[hpre & 7u] : 1u;
}
uint32_t apb_divider(uint32_t ppre) {
  static constexpr uint32_t kDiv[4] = {2, 4, 8, 16};
  return (ppre & 4u) ? kDiv[ppre & 3u] : 1u;
}
}  // namespace

bool bank_read(const RegisterBank& bank, uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  const int i = bank.find(offset);
  if (i < 0) {
    why = unmodelled_offset(offset);
    return false;
  }
  if (size != 4) {
    why = bad_size(bank.spec(i).name, size);
    return false;
  }
  value = bank.value(i);
  return true;
}

bool bank_write(RegisterBank& bank, uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  const int i = bank.find(offset);
  if (i < 0) {
    why = unmodelled_offset(offset);
    return false;
  }
  if (size != 4) {
    why = bad_size(bank.spec(i).name, size);
    return false;
  }
  return bank.store(i, value, why);
}

Rcc::Rcc(uint32_t hse_hz) : hse_hz_(hse_hz), regs_(rcc_registers()) { reset(); }

void Rcc::reset() {
  regs_.reset();
  update_ready_flags();
  update_tree();
}

bool Rcc::clock_enabled(rcc::Bus bus, uint32_t bit_mask) const {
  uint32_t off = rcc::AHB1ENR;
  switch (bus) {
    case rcc::Bus::ahb1: off = rcc::AHB1ENR; break;
    case rcc::Bus::ahb2: off = rcc::AHB2ENR; break;
    case rcc::Bus::ahb3: off = rcc::AHB3ENR; break;
    case rcc::Bus::apb1: off = rcc::APB1ENR; break;
    case rcc::Bus::apb2: off = rcc::APB2ENR; break;
  }
  return (regs_.at(off) & bit_mask) == bit_mask;
}

uint32_t Rcc::pll_hz() const {
  const uint32_t cfg = regs_.at(rcc::PLLCFGR);
  const uint32_t m = cfg & 0x3Fu;
  const uint32_t n = (cfg >> 6) & 0x1FFu;
  const uint32_t p = 2u * (((cfg >> 16) & 3u) + 1u);
  const uint64_t in = (cfg & kPllSrcHse) ? hse_hz_ : rcc::kHsiHz;
  // RM0090 7.3.2: 2 <= M <= 63, 50 <= N <= 432, VCO input 1..2 MHz, VCO output 100..432 MHz.
  if (m < 2 || n < 50 || n > 432) return 0;
  const uint64_t vco_in = in / m;
  const uint64_t vco = in * n / m;
  if (vco_in < 950'000u || vco_in > 2'100'000u || vco < 100'000'000u || vco > 432'000'000u) return 0;
  return static_cast<uint32_t>(vco / p);
}

void Rcc::update_ready_flags() {
  uint32_t& cr = regs_.at(rcc::CR);
  cr = (cr & ~(HSIRDY | HSERDY | PLLRDY)) | ((cr & HSION) ? HSIRDY : 0u) |
       ((cr & HSEON) ? HSERDY : 0u) | ((cr & PLLON) ? PLLRDY : 0u);
  // SWS follows SW once the chosen source is ready (RM0090 7.3.3).
  uint32_t& cfgr = regs_.at(rcc::CFGR);
  const uint32_t sw = cfgr & 3u;
  const bool ready = (sw == 0 && (cr & HSIRDY)) || (sw == 1 && (cr & HSERDY)) || (sw == 2 && (cr & PLLRDY));
  if (ready) cfgr = (cfgr & ~0xCu) | (sw << 2);
}

void Rcc::update_tree() {
  const uint32_t cfgr = regs_.at(rcc::CFGR);
  const uint32_t sws = (cfgr >> 2) & 3u;
  ClockTreeHz t;
  t.sysclk = sws == 1 ? hse_hz_ : sws == 2 ? pll_hz() : rcc::kHsiHz;
  t.hclk = t.sysclk / ahb_divider((cfgr >> 4) & 0xFu);
  const uint32_t d1 = apb_divider((cfgr >> 10) & 7u);
  const uint32_t d2 = apb_divider((cfgr >> 13) & 7u);
  t.pclk1 = t.hclk / d1;
  t.pclk2 = t.hclk / d2;
  t.tim_apb1 = d1 == 1 ? t.pclk1 : 2 * t.pclk1;  // RM0090 7.2: x2 when the APB divider is not 1
  t.tim_apb2 = d2 == 1 ? t.pclk2 : 2 * t.pclk2;
  const bool changed = t.hclk != clocks_.hclk || t.pclk1 != clocks_.pclk1 || t.pclk2 != clocks_.pclk2 ||
                       t.sysclk != clocks_.sysclk;
  clocks_ = t;
  if (changed && on_change_) on_change_(clocks_);
}

bool Rcc::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  return bank_read(regs_, offset, size, value, why);
}

bool Rcc::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (offset == rcc::CR) {
    // An oscillator or the PLL in use as SYSCLK cannot be switched off (RM0090 7.3.1).
    const uint32_t sws = (regs_.at(rcc::CFGR) >> 2) & 3u;
    const uint32_t pll_src_hse = regs_.at(rcc::PLLCFGR) & kPllSrcHse;
    if (sws == 0) value |= HSION;
    if (sws == 1 || (sws == 2 && pll_src_hse)) value |= HSEON;
    if (sws == 2) value |= PLLON | (pll_src_hse ? 0u : HSION);
    const bool pll_turning_on = (value & PLLON) && !(regs_.at(rcc::CR) & PLLON);
    if (pll_turning_on && pll_hz() == 0) {
      why = "RCC_CR: PLLON with PLLCFGR " + hex32(regs_.at(rcc::PLLCFGR)) +
            " outside RM0090's ranges (M 2..63, N 50..432, VCO in 1..2 MHz, VCO out 100..432 MHz)";
      return false;
    }
  }
  if (offset == rcc::CFGR && (value & 3u) == 3u) {
    why = "RCC_CFGR: SW = 3 is not allowed";
    return false;
  }
  if (offset == rcc::PLLCFGR && (regs_.at(rcc::CR) & PLLON)) {
    why = "RCC_PLLCFGR: written while the PLL is on (RM0090: configure only with PLLON = 0)";
    return false;
  }
  if (!bank_write(regs_, offset, size, value, why)) return false;
  if (offset == rcc::CSR && (value & kCsrRmvf)) {
    regs_.at(rcc::CSR) &= ~(kCsrResetFlags | kCsrRmvf);
  }
  update_ready_flags();
  update_tree();
  return true;
}

FlashInterface::FlashInterface()
    : regs_({
          {0x00, "FLASH_ACR", 0, 0x00001F07u, 0x00001F07u},  // LATENCY, PRFTEN, ICEN, DCEN, ICRST, DCRST
          {0x04, "FLASH_KEYR", 0, 0xFFFFFFFFu, 0},
          {0x08, "FLASH_OPTKEYR", 0, 0xFFFFFFFFu, 0},
          {0x0C, "FLASH_SR", 0, 0x000000F3u, 0},
          {0x10, "FLASH_CR", 0x80000000u, 0x810103FFu, 0},
          {0x14, "FLASH_OPTCR", 0x0FFFAAEDu, 0x0FFFFFFFu, 0},
      }) {}

bool FlashInterface::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  return bank_read(regs_, offset, size, value, why);
}
bool FlashInterface::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (!bank_write(regs_, offset, size, value, why)) {
    why += " (flash programming is not modelled)";
    return false;
  }
  regs_.at(0x00) &= ~0x1800u;  // ICRST/DCRST: cache resets complete at once
  return true;
}

Pwr::Pwr()
    : regs_({
          {0x00, "PWR_CR", 0x00004000u, 0x000043FFu, 0x00004000u},  // VOS modelled
          {0x04, "PWR_CSR", 0x00004000u, 0x00000300u, 0},           // VOSRDY set
      }) {}

bool Pwr::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  return bank_read(regs_, offset, size, value, why);
}
bool Pwr::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  return bank_write(regs_, offset, size, value, why);
}

}  // namespace emulators::stm32f4
