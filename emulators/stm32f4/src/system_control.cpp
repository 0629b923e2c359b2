#include "emulators/stm32f4/system_control.hpp"

namespace emulators::stm32f4 {

namespace {
constexpr uint32_t kIprEnd = scs::IPR + kIrqCount;         // one byte per IRQ
constexpr uint32_t kIrqWords = (kIrqCount + 31) / 32;      // ISER0..ISER2
constexpr uint32_t kAircrKey = 0x05FAu;
constexpr uint32_t kAircrReadKey = 0xFA05u;
constexpr uint32_t kAircrSysResetReq = 1u << 2;
constexpr uint32_t kShcsrEnables = (1u << 16) | (1u << 17) | (1u << 18);  // MEM, BUS, USG

bool in_priority_bytes(uint32_t offset) {
  return (offset >= scs::IPR && offset < kIprEnd) || (offset >= scs::SHPR1 && offset < scs::SHPR3 + 4);
}
}  // namespace

void SystemControl::reset() {
  nvic_.reset();
  systick_.reset();
  vtor_ = 0;
  ccr_ = scs::kCcrStkAlign;
  cfsr_ = hfsr_ = cpacr_ = demcr_ = fpcar_ = 0;
  fpccr_ = scs::kFpccrReset;
  current_exception_ = 0;
  reset_requested_ = false;
  dwt_.set_trace_enabled(false);
}

void SystemControl::record_fault(uint32_t cfsr_bits, bool forced_to_hard_fault) {
  cfsr_ |= cfsr_bits;
  if (forced_to_hard_fault) hfsr_ |= scs::kHfsrForced;
}

int SystemControl::priority_slot(uint32_t byte_offset) const {
  if (byte_offset >= scs::IPR && byte_offset < kIprEnd) return exc::irq(static_cast<int>(byte_offset - scs::IPR));
  if (byte_offset >= scs::SHPR1 && byte_offset < scs::SHPR3 + 4) {
    const int e = 4 + static_cast<int>(byte_offset - scs::SHPR1);
    // Reserved bytes: 7..10 and 13 have no exception.
    if (e == exc::mem_manage || e == exc::bus_fault || e == exc::usage_fault || e == exc::svcall ||
        e == exc::debug_monitor || e == exc::pendsv || e == exc::systick) {
      return e;
    }
  }
  return 0;
}

bool SystemControl::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (in_priority_bytes(offset)) {
    value = 0;
    for (unsigned i = 0; i < size; ++i) {
      const int e = priority_slot(offset + i);
      if (e != 0) value |= uint32_t{nvic_.priority_byte(e)} << (8 * i);
    }
    return true;
  }
  if (offset >= scs::CFSR && offset < scs::CFSR + 4 && offset + size <= scs::CFSR + 4) {
    value = (cfsr_ >> (8 * (offset - scs::CFSR))) & (size == 4 ? 0xFFFFFFFFu : (1u << (8 * size)) - 1u);
    return true;
  }
  if (size != 4 || (offset & 3u) != 0) {
    why = bad_size("SCS register", size);
    return false;
  }
  return read_word(offset, value, why);
}

bool SystemControl::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (in_priority_bytes(offset)) {
    for (unsigned i = 0; i < size; ++i) {
      const int e = priority_slot(offset + i);
      const auto byte = static_cast<uint8_t>(value >> (8 * i));
      if (e != 0) nvic_.set_priority_byte(e, byte);
    }
    return true;
  }
  if (offset >= scs::CFSR && offset < scs::CFSR + 4 && offset + size <= scs::CFSR + 4) {
    cfsr_ &= ~(value << (8 * (offset - scs::CFSR)));  // write-one-to-clear
    return true;
  }
  if (size != 4 || (offset & 3u) != 0) {
    why = bad_size("SCS register", size);
    return false;
  }
  return write_word(offset, value, why);
}

bool SystemControl::read_word(uint32_t offset, uint32_t& value, std::string& why) {
  if (offset >= scs::SYSTICK && offset < scs::SYSTICK + 0x10) {
    return systick_.read(offset - scs::SYSTICK, value, why);
  }
  for (uint32_t base : {scs::ISER, scs::ICER, scs::ISPR, scs::ICPR, scs::IABR}) {
    if (offset >= base && offset < base + 4 * kIrqWords) {
      const int first = static_cast<int>((offset - base) / 4 * 32);
      value = 0;
      for (int b = 0; b < 32 && first + b < kIrqCount; ++b) {
        const int e = exc::irq(first + b);
        bool on = false;
        if (base == scs::ISER || base == scs::ICER) on = nvic_.enabled(e);
        else if (base == scs::ISPR || base == scs::ICPR) on = nvic_.pending(e);
        else on = nvic_.active(e);
        if (on) value |= 1u << b;
      }
      return true;
    }
  }
  switch (offset) {
    case scs::ICTR: value = kIrqWords - 1; return true;  // INTLINESNUM: up to 96 lines
    case scs::ACTLR: value = 0; return true;
    case scs::CPUID: value = scs::kCpuidCortexM4r0p1; return true;
    case scs::ICSR: {
      const int pending = nvic_.highest_pending();
      bool irq_pending = false;
      for (int i = 0; i < kIrqCount; ++i) irq_pending = irq_pending || nvic_.pending(exc::irq(i));
      value = static_cast<uint32_t>(current_exception_) & 0x1FFu;
      if (current_exception_ == 0 || nvic_.only_active(current_exception_)) value |= 1u << 11;  // RETTOBASE
      value |= (static_cast<uint32_t>(pending) & 0x1FFu) << 12;
      if (irq_pending) value |= 1u << 22;
      if (nvic_.pending(exc::systick)) value |= 1u << 26;
      if (nvic_.pending(exc::pendsv)) value |= 1u << 28;
      if (nvic_.pending(exc::nmi)) value |= 1u << 31;
      return true;
    }
    case scs::VTOR: value = vtor_; return true;
    case scs::AIRCR: value = (kAircrReadKey << 16) | (nvic_.prigroup() << 8); return true;
    case scs::SCR: value = 0; return true;
    case scs::CCR: value = ccr_; return true;
    case scs::SHCSR: {
      value = 0;
      if (nvic_.active(exc::mem_manage)) value |= 1u << 0;
      if (nvic_.active(exc::bus_fault)) value |= 1u << 1;
      if (nvic_.active(exc::usage_fault)) value |= 1u << 3;
      if (nvic_.active(exc::svcall)) value |= 1u << 7;
      if (nvic_.active(exc::debug_monitor)) value |= 1u << 8;
      if (nvic_.active(exc::pendsv)) value |= 1u << 10;
      if (nvic_.active(exc::systick)) value |= 1u << 11;
      if (nvic_.pending(exc::usage_fault)) value |= 1u << 12;
      if (nvic_.pending(exc::mem_manage)) value |= 1u << 13;
      if (nvic_.pending(exc::bus_fault)) value |= 1u << 14;
      if (nvic_.pending(exc::svcall)) value |= 1u << 15;
      if (nvic_.enabled(exc::mem_manage)) value |= 1u << 16;
      if (nvic_.enabled(exc::bus_fault)) value |= 1u << 17;
      if (nvic_.enabled(exc::usage_fault)) value |= 1u << 18;
      return true;
    }
    case scs::HFSR: value = hfsr_; return true;
    case scs::DFSR: value = 0; return true;
    case scs::MMFAR: case scs::BFAR: case scs::AFSR: value = 0; return true;  // no MPU/bus faults modelled
    case scs::CPACR: value = cpacr_; return true;
    case scs::DHCSR: value = 0; return true;  // no debugger attached
    case scs::DEMCR: value = demcr_; return true;
    case scs::FPCCR: value = fpccr_; return true;
    case scs::FPCAR: value = fpcar_; return true;
    case scs::FPDSCR: value = 0; return true;
    default: why = unmodelled_offset(offset); return false;
  }
}

bool SystemControl::write_word(uint32_t offset, uint32_t value, std::string& why) {
  if (offset >= scs::SYSTICK && offset < scs::SYSTICK + 0x10) {
    return systick_.write(offset - scs::SYSTICK, value, why);
  }
  for (uint32_t base : {scs::ISER, scs::ICER, scs::ISPR, scs::ICPR}) {
    if (offset >= base && offset < base + 4 * kIrqWords) {
      const int first = static_cast<int>((offset - base) / 4 * 32);
      for (int b = 0; b < 32 && first + b < kIrqCount; ++b) {
        if ((value & (1u << b)) == 0) continue;
        const int e = exc::irq(first + b);
        if (base == scs::ISER) nvic_.set_enabled(e, true);
        else if (base == scs::ICER) nvic_.set_enabled(e, false);
        else if (base == scs::ISPR) nvic_.set_pending(e);
        else nvic_.clear_pending(e);
      }
      return true;
    }
  }
  switch (offset) {
    case scs::ACTLR:
      if (value != 0) { why = "ACTLR: DISMCYCINT/DISDEFWBUF/DISFOLD/DISFPCA/DISOOFP are not modelled"; return false; }
      return true;
    case scs::ICSR: {
      const uint32_t modelled = (1u << 31) | (1u << 28) | (1u << 27) | (1u << 26) | (1u << 25);
      if ((value & ~modelled) != 0) { why = "ICSR: only NMIPENDSET, PENDSVSET/CLR, PENDSTSET/CLR are writable"; return false; }
      if (value & (1u << 31)) nvic_.set_pending(exc::nmi);
      if (value & (1u << 28)) nvic_.set_pending(exc::pendsv);
      if (value & (1u << 27)) nvic_.clear_pending(exc::pendsv);
      if (value & (1u << 26)) nvic_.set_pending(exc::systick);
      if (value & (1u << 25)) nvic_.clear_pending(exc::systick);
      return true;
    }
    case scs::VTOR: vtor_ = value & 0x3FFFFE00u; return true;  // TBLOFF, 512-byte aligned (98 vectors)
    case scs::AIRCR:
      if ((value >> 16) != kAircrKey) return true;  // writes without VECTKEY are ignored (B3.2.6)
      if ((value & 0xFFFFu & ~(7u << 8) & ~kAircrSysResetReq) != 0) {
        why = "AIRCR: VECTRESET/VECTCLRACTIVE/ENDIANNESS are not modelled (wrote " + hex32(value) + ")";
        return false;
      }
      nvic_.set_prigroup((value >> 8) & 7u);
      if (value & kAircrSysResetReq) reset_requested_ = true;
      return true;
    case scs::SCR:
      if (value != 0) { why = "SCR: SLEEPONEXIT/SLEEPDEEP/SEVONPEND are not modelled (wrote " + hex32(value) + ")"; return false; }
      return true;
    case scs::CCR:
      if ((value & ~scs::kCcrStkAlign) != 0) {
        why = "CCR: only STKALIGN is modelled (wrote " + hex32(value) + ")";
        return false;
      }
      ccr_ = value;
      return true;
    case scs::SHCSR:
      if ((value & ~kShcsrEnables) != 0) { why = "SHCSR: only the three fault enables are writable here (wrote " + hex32(value) + ")"; return false; }
      nvic_.set_enabled(exc::mem_manage, (value & (1u << 16)) != 0);
      nvic_.set_enabled(exc::bus_fault, (value & (1u << 17)) != 0);
      nvic_.set_enabled(exc::usage_fault, (value & (1u << 18)) != 0);
      return true;
    case scs::HFSR: hfsr_ &= ~value; return true;  // write-one-to-clear
    case scs::CPACR:
      // Kept for read-back; Unicorn's FPU is always on (CP10/CP11 never trap).
      cpacr_ = value & 0x00F00000u;
      return true;
    case scs::DEMCR:
      if ((value & ~scs::kDemcrTrcEna) != 0) { why = "DEMCR: only TRCENA is modelled (wrote " + hex32(value) + ")"; return false; }
      demcr_ = value;
      dwt_.set_trace_enabled((value & scs::kDemcrTrcEna) != 0);
      return true;
    case scs::STIR:
      if ((value & 0x1FFu) >= static_cast<uint32_t>(kIrqCount)) { why = "STIR: no IRQ " + std::to_string(value & 0x1FFu); return false; }
      nvic_.set_pending(exc::irq(static_cast<int>(value & 0x1FFu)));
      return true;
    case scs::FPCCR:
      // The host stacks the FP context eagerly whenever CONTROL.FPCA is set,
      // which is what LSPEN = 0 does and, for the stacked values, LSPEN = 1 too.
      if ((value & (1u << 31)) == 0) { why = "FPCCR: clearing ASPEN is not modelled (the CPU model always sets FPCA)"; return false; }
      fpccr_ = value & 0xC0000000u;
      return true;
    case scs::FPCAR: fpcar_ = value & ~7u; return true;
    case scs::FPDSCR:
      if (value != 0) { why = "FPDSCR: a non-default FP context is not modelled"; return false; }
      return true;
    default: why = unmodelled_offset(offset); return false;
  }
}

}  // namespace emulators::stm32f4
