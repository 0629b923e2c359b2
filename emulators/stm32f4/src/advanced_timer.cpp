#include "emulators/stm32f4/advanced_timer.hpp"

#include <algorithm>

namespace emulators::stm32f4 {

namespace {
using namespace tim;
constexpr uint32_t kApb2Tim1 = 1u << 0;
constexpr uint32_t kCr1Modelled = CEN | ARPE | (1u << 2) /*URS*/ | (3u << 8) /*CKD*/;
// Per channel in CCMRx: CCxS (2 bits, 00 = output), OCxFE, OCxPE, OCxM (3 bits).
uint32_t channel_bits(uint32_t ccmr, int c_in_reg) { return (ccmr >> (8 * c_in_reg)) & 0xFFu; }
}  // namespace

AdvancedTimer::AdvancedTimer(const SimClock& clock, const Rcc& rcc) : clock_(clock), rcc_(rcc) {
  for (int c = 0; c < 4; ++c) last_[static_cast<size_t>(c)] = {c + 1, false, 0, 0, 0};
}

uint64_t AdvancedTimer::tick_ps(uint32_t psc) const {
  const uint32_t hz = rcc_.clocks().tim_apb2;
  return hz == 0 ? 0 : (uint64_t{psc} + 1) * kPsPerSecond / hz;
}

bool AdvancedTimer::preload_pending() const {
  if (psc_ != shadow_psc_ || arr_ != shadow_arr_) return true;
  return ccr_ != shadow_ccr_;
}

uint64_t AdvancedTimer::next_event_ps() const {
  if (!running() || !preload_pending() || period_ps() == 0) return kNever;
  const uint64_t now = clock_.now_ps();
  const uint64_t p = period_ps();
  // The first overflow after the period start that is not in the past.
  const uint64_t elapsed = now - period_start_ps_;
  uint64_t periods = elapsed / p;
  if (periods == 0 || elapsed % p != 0) ++periods;
  return period_start_ps_ + periods * p;
}

void AdvancedTimer::advance() {
  const uint64_t at = next_event_ps();
  if (at != kNever && at <= clock_.now_ps()) update_event(at);
}

void AdvancedTimer::update_event(uint64_t at_ps) {
  shadow_psc_ = psc_;
  shadow_arr_ = arr_;
  shadow_ccr_ = ccr_;
  period_start_ps_ = at_ps;
  stopped_cnt_ = 0;
  report();
}

PwmOutput AdvancedTimer::output(int channel) const {
  const int c = channel - 1;
  PwmOutput o{channel, false, period_ps(), 0, period_start_ps_};
  const uint32_t bits = channel_bits(c < 2 ? ccmr1_ : ccmr2_, c % 2);
  const uint32_t mode = (bits >> 4) & 7u;
  o.driven = running() && (bdtr_ & MOE) && (ccer_ & (1u << (4 * c)));
  const uint64_t ticks = uint64_t{shadow_arr_} + 1;
  const uint64_t ccr = std::min<uint64_t>(shadow_ccr_[static_cast<size_t>(c)], ticks);
  uint64_t high_ticks = 0;
  if (mode == 6) high_ticks = ccr;              // PWM1: active while CNT < CCR
  else if (mode == 7) high_ticks = ticks - ccr; // PWM2: inactive while CNT < CCR
  else if (mode == 5) high_ticks = ticks;       // forced active
  if (ccer_ & (1u << (4 * c + 1))) high_ticks = ticks - high_ticks;  // CCxP: active low
  o.high_ps = high_ticks * tick_ps(shadow_psc_);
  if (!o.driven) o.high_ps = 0;
  return o;
}

void AdvancedTimer::report() {
  for (int ch = 1; ch <= 4; ++ch) {
    const PwmOutput o = output(ch);
    PwmOutput& l = last_[static_cast<size_t>(ch - 1)];
    if (o.driven != l.driven || o.high_ps != l.high_ps || o.period_ps != l.period_ps) {
      l = o;
      if (on_output_) on_output_(o);
    }
  }
}

bool AdvancedTimer::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::apb2, kApb2Tim1)) {
    why = "TIM1 read with its RCC clock enable off: reads 0";
    value = 0;
    return true;
  }
  if (size != 4 && size != 2) { why = bad_size("TIM1", size); return false; }
  advance();
  switch (offset) {
    case CR1: value = cr1_; return true;
    case CR2: case SMCR: case DIER: case RCR: case DCR: value = 0; return true;
    case CCMR1: value = ccmr1_; return true;
    case CCMR2: value = ccmr2_; return true;
    case CCER: value = ccer_; return true;
    case CNT: {
      if (!running() || period_ps() == 0) { value = stopped_cnt_; return true; }
      const uint64_t in_period = (clock_.now_ps() - period_start_ps_) % period_ps();
      value = static_cast<uint32_t>(in_period / tick_ps(shadow_psc_));
      return true;
    }
    case PSC: value = psc_; return true;
    case ARR: value = arr_; return true;
    case CCR1: case CCR1 + 4: case CCR1 + 8: case CCR1 + 12: value = ccr_[(offset - CCR1) / 4]; return true;
    case BDTR: value = bdtr_; return true;
    case SR: why = "TIM1_SR: the status flags are not modelled"; return false;
    default: why = unmodelled_offset(offset); return false;
  }
}

bool AdvancedTimer::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::apb2, kApb2Tim1)) {
    why = "TIM1 written with its RCC clock enable off: write dropped";
    return true;
  }
  if (size != 4 && size != 2) { why = bad_size("TIM1", size); return false; }
  advance();
  auto refuse = [&](const char* what) {
    why = std::string("TIM1: ") + what + " (wrote " + hex32(value) + " at offset " + hex32(offset) + ") is not modelled";
    return false;
  };
  switch (offset) {
    case CR1: {
      if (value & ~kCr1Modelled & 0x3FFu) return refuse("UDIS/OPM/down or centre-aligned counting");
      const bool starting = (value & CEN) && !running();
      cr1_ = value & 0x3FFu;
      if (starting) period_start_ps_ = clock_.now_ps() - uint64_t{stopped_cnt_} * tick_ps(shadow_psc_);
      report();
      return true;
    }
    case CR2: case SMCR: case DIER: case RCR: case DCR:
      if ((value & 0xFFFFu) != 0) return refuse("CR2/SMCR/DIER/RCR/DCR (triggers, slave mode, interrupts, DMA, repetition)");
      return true;
    case SR:
      return true;  // clearing flags: the flags themselves are not modelled (reads are refused)
    case EGR:
      if (value & ~UG & 0xFFu) return refuse("EGR events other than UG");
      if (value & UG) update_event(clock_.now_ps());
      return true;
    case CCMR1:
    case CCMR2:
      for (int c = 0; c < 2; ++c) {
        const uint32_t bits = channel_bits(value, c);
        const uint32_t mode = (bits >> 4) & 7u;
        if ((bits & 3u) != 0) return refuse("input capture (CCxS != 00)");
        if (bits & 0x80u) return refuse("OCxCE (clear on ETRF)");
        if (mode != 0 && mode != 4 && mode != 5 && mode != 6 && mode != 7) return refuse("output compare modes other than frozen, forced and PWM");
        // OCxPE = 0 (no preload) takes CCR at once: not modelled, the port always preloads.
        if ((mode == 6 || mode == 7) && !(bits & 0x08u)) return refuse("PWM without OCxPE preload");
      }
      (offset == CCMR1 ? ccmr1_ : ccmr2_) = value & 0xFFFFu;
      report();
      return true;
    case CCER:
      if (value & 0x4444u) return refuse("complementary outputs (CCxNE)");
      ccer_ = value & 0x3333u;
      report();
      return true;
    case CNT:
      if (running()) return refuse("writing CNT while the counter runs");
      stopped_cnt_ = value & 0xFFFFu;
      return true;
    case PSC: psc_ = value & 0xFFFFu; return true;
    case ARR:
      if (!(cr1_ & ARPE) && running()) return refuse("ARR without ARPE while running");
      arr_ = value & 0xFFFFu;
      return true;
    case CCR1: case CCR1 + 4: case CCR1 + 8: case CCR1 + 12:
      ccr_[(offset - CCR1) / 4] = value & 0xFFFFu;
      return true;
    case BDTR:
      if (value & ~MOE & 0xFFFFu) return refuse("dead time, break, lock, AOE, OSSR/OSSI");
      bdtr_ = value & 0xFFFFu;
      report();
      return true;
    default: why = unmodelled_offset(offset); return false;
  }
}

}  // namespace emulators::stm32f4
