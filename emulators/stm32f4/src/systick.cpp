#include "emulators/stm32f4/systick.hpp"

#include "emulators/stm32f4/peripheral.hpp"

namespace emulators::stm32f4 {

void SysTick::reset() {
  ctrl_ = 0;
  load_ = 0;
  countflag_ = false;
  anchor_tick_ = ticks_at(clock_.cycles());
  anchor_value_ = 0;
  seen_crossings_ = 0;
}

uint64_t SysTick::ticks_at(uint64_t cycle) const {
  return (ctrl_ & systick::kClkSourceCpu) ? cycle : cycle / systick::kExternalDivider;
}

// The counter reaches zero first after anchor_value_ ticks (or, from zero,
// after one reload tick plus LOAD ticks), then every LOAD + 1 ticks.
uint64_t SysTick::crossings(uint64_t t) const {
  const uint64_t first = anchor_value_ > 0 ? anchor_value_ : uint64_t{load_} + 1;
  if (anchor_value_ == 0 && load_ == 0) return 0;
  if (t < first) return 0;
  if (load_ == 0) return 1;
  return 1 + (t - first) / (uint64_t{load_} + 1);
}

uint32_t SysTick::current_value() const {
  if (!running()) return anchor_value_;
  const uint64_t t = ticks_at(clock_.cycles()) - anchor_tick_;
  if (anchor_value_ > 0 && t <= anchor_value_) return anchor_value_ - static_cast<uint32_t>(t);
  const uint64_t first_reload = anchor_value_ > 0 ? uint64_t{anchor_value_} + 1 : 1;
  if (t < first_reload) return 0;
  if (load_ == 0) return 0;
  return load_ - static_cast<uint32_t>((t - first_reload) % (uint64_t{load_} + 1));
}

void SysTick::advance() {
  if (!running()) return;
  const uint64_t n = crossings(ticks_at(clock_.cycles()) - anchor_tick_);
  if (n > seen_crossings_) {
    seen_crossings_ = n;
    countflag_ = true;
    if (ctrl_ & systick::kTickInt) nvic_.set_pending(exc::systick);
  }
}

uint64_t SysTick::next_event_cycle() const {
  if (!running() || (anchor_value_ == 0 && load_ == 0)) return kNever;
  const uint64_t first = anchor_value_ > 0 ? anchor_value_ : uint64_t{load_} + 1;
  uint64_t next_tick;  // ticks since the anchor of crossing number seen_crossings_ + 1
  if (seen_crossings_ == 0) {
    next_tick = first;
  } else {
    if (load_ == 0) return kNever;
    next_tick = first + seen_crossings_ * (uint64_t{load_} + 1);
  }
  const uint64_t abs_tick = anchor_tick_ + next_tick;
  return (ctrl_ & systick::kClkSourceCpu) ? abs_tick : abs_tick * systick::kExternalDivider;
}

void SysTick::reanchor(uint32_t value) {
  anchor_tick_ = ticks_at(clock_.cycles());
  anchor_value_ = value;
  seen_crossings_ = 0;
}

bool SysTick::read(uint32_t offset, uint32_t& value, std::string& why) {
  advance();
  switch (offset) {
    case systick::CTRL:
      value = ctrl_ | (countflag_ ? systick::kCountFlag : 0u);
      countflag_ = false;  // COUNTFLAG clears on read
      return true;
    case systick::LOAD: value = load_; return true;
    case systick::VAL: value = current_value(); return true;
    default:
      why = "SYST_CALIB and offsets past it are not modelled";
      return false;
  }
}

bool SysTick::write(uint32_t offset, uint32_t value, std::string& why) {
  advance();
  switch (offset) {
    case systick::CTRL: {
      const uint32_t v = value & (systick::kEnable | systick::kTickInt | systick::kClkSourceCpu);
      const uint32_t before = current_value();
      ctrl_ = v;
      reanchor(before);
      return true;
    }
    case systick::LOAD: {
      // The new reload applies from the next reload on: re-anchor at the
      // current count so the remaining count down is kept.
      const uint32_t before = current_value();
      load_ = value & systick::kMax;
      reanchor(before);
      return true;
    }
    case systick::VAL:
      // Any write clears the counter and COUNTFLAG.
      countflag_ = false;
      reanchor(0);
      return true;
    default:
      why = "SYST_CALIB is not modelled";
      return false;
  }
}

}  // namespace emulators::stm32f4
