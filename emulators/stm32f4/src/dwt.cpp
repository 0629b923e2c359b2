#include "emulators/stm32f4/dwt.hpp"

namespace emulators::stm32f4 {

uint32_t Dwt::cyccnt() const {
  if (!counting()) return base_count_;
  return base_count_ + static_cast<uint32_t>(clock_.cycles() - base_cycle_);
}

void Dwt::freeze() {
  base_count_ = cyccnt();
  base_cycle_ = clock_.cycles();
}

void Dwt::set_trace_enabled(bool on) {
  freeze();
  trace_enabled_ = on;
}

bool Dwt::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (size != 4) {
    why = bad_size("DWT", size);
    return false;
  }
  switch (offset) {
    case dwt::CTRL: value = ctrl_; return true;
    case dwt::CYCCNT: value = cyccnt(); return true;
    default: why = unmodelled_offset(offset); return false;
  }
}

bool Dwt::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (size != 4) {
    why = bad_size("DWT", size);
    return false;
  }
  switch (offset) {
    case dwt::CTRL:
      if ((value & ~(dwt::kCycCntEna | 0xF0000000u)) != 0) {
        why = "DWT_CTRL: only CYCCNTENA is modelled (wrote " + hex32(value) + ")";
        return false;
      }
      freeze();
      ctrl_ = (ctrl_ & ~dwt::kCycCntEna) | (value & dwt::kCycCntEna);
      return true;
    case dwt::CYCCNT:
      base_count_ = value;
      base_cycle_ = clock_.cycles();
      return true;
    case dwt::LAR:
      // The Cortex-M4 DWT has no software lock (LSR reads 0): the key is kept, nothing locks.
      lar_ = value;
      return true;
    default: why = unmodelled_offset(offset); return false;
  }
}

}  // namespace emulators::stm32f4
