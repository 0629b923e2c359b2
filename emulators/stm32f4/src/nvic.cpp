#include "emulators/stm32f4/nvic.hpp"

namespace emulators::stm32f4 {

namespace {
constexpr std::size_t idx(int e) { return static_cast<std::size_t>(e); }
}  // namespace

void Nvic::reset() {
  lines_.fill(false);
  pending_.fill(false);
  active_.fill(false);
  enabled_.fill(false);
  priority_.fill(0);
  prigroup_ = 0;
  // Always-enabled exceptions; IRQs and the three configurable faults start disabled.
  for (int e : {exc::nmi, exc::hard_fault, exc::svcall, exc::debug_monitor, exc::pendsv, exc::systick}) {
    enabled_[idx(e)] = true;
  }
  attention_ = true;
}

void Nvic::set_irq_line(int irq, bool level) {
  const int e = exc::irq(irq);
  if (lines_[idx(e)] == level) return;
  lines_[idx(e)] = level;
  if (level) set_pending(e);
}

void Nvic::set_pending(int exception) {
  pending_[idx(exception)] = true;
  attention_ = true;
}

void Nvic::clear_pending(int exception) {
  pending_[idx(exception)] = lines_[idx(exception)];
  attention_ = true;
}

void Nvic::set_enabled(int exception, bool on) {
  enabled_[idx(exception)] = on;
  attention_ = true;
}

bool Nvic::enabled(int exception) const { return enabled_[idx(exception)]; }

void Nvic::set_priority_byte(int exception, uint8_t value) {
  if (exception < exc::mem_manage) return;  // fixed priorities
  priority_[idx(exception)] = value & kPriorityMask;
  attention_ = true;
}

int Nvic::priority(int exception) const {
  switch (exception) {
    case exc::reset: return -3;
    case exc::nmi: return -2;
    case exc::hard_fault: return -1;
    default: return priority_[idx(exception)];
  }
}

int Nvic::group_priority(int priority) const {
  if (priority < 0) return priority;
  // PRIGROUP n: bits [7:n+1] are the group priority (PM0214 table 51).
  const int sub_mask = (2 << prigroup_) - 1;
  return priority & ~sub_mask & 0xFF;
}

int Nvic::execution_priority(bool primask, uint8_t basepri, bool faultmask) const {
  int p = kNoExceptionPriority;
  for (int e = 1; e < kExceptionCount; ++e) {
    if (active_[idx(e)]) {
      const int g = group_priority(priority(e));
      if (g < p) p = g;
    }
  }
  const uint8_t bp = basepri & kPriorityMask;
  if (bp != 0) {
    const int g = group_priority(bp);
    if (g < p) p = g;
  }
  if (primask && p > 0) p = 0;
  if (faultmask && p > -1) p = -1;
  return p;
}

int Nvic::highest_pending() const {
  int best = 0;
  int best_prio = kNoExceptionPriority + 1;
  for (int e = 2; e < kExceptionCount; ++e) {
    if (!pending_[idx(e)] || !enabled_[idx(e)]) continue;
    const int p = priority(e);
    if (p < best_prio) {  // ties: the lower exception number wins
      best_prio = p;
      best = e;
    }
  }
  return best;
}

int Nvic::preempting(int execution_priority) const {
  const int e = highest_pending();
  if (e == 0) return 0;
  return group_priority(priority(e)) < execution_priority ? e : 0;
}

bool Nvic::only_active(int exception) const {
  for (int e = 1; e < kExceptionCount; ++e) {
    if (active_[idx(e)] != (e == exception)) return false;
  }
  return true;
}

void Nvic::activate(int exception) {
  pending_[idx(exception)] = false;
  active_[idx(exception)] = true;
  attention_ = true;
}

void Nvic::deactivate(int exception) {
  active_[idx(exception)] = false;
  if (lines_[idx(exception)]) pending_[idx(exception)] = true;
  attention_ = true;
}

}  // namespace emulators::stm32f4
