// Exception entry and return done by the host (ARMv7-M ARM B1.5.6-B1.5.8):
// Unicorn leaves both to the embedder. Entry pushes the basic frame (and the
// extended frame with S0-S15 and FPSCR when CONTROL.FPCA is set) on the
// stack in use, 8-byte aligned with xPSR bit 9 recording the padding, sets
// LR to EXC_RETURN, IPSR to the exception and PC to its vector. Return pops
// the frame from the stack EXC_RETURN names, or tail-chains into a pending
// exception that may preempt the context being returned to.
#include "machine_core.hpp"

namespace emulators::stm32f4 {

int Machine::execution_priority() {
  const Core& c = *core_;
  const bool primask = (c.reg(UC_ARM_REG_PRIMASK) & 1u) != 0;
  const bool faultmask = (c.reg(UC_ARM_REG_FAULTMASK) & 1u) != 0;
  const auto basepri = static_cast<uint8_t>(c.reg(UC_ARM_REG_BASEPRI));
  return nvic_.execution_priority(primask, basepri, faultmask);
}

bool Machine::try_take_exception() {
  nvic_.clear_attention();
  const int e = nvic_.preempting(execution_priority());
  // A pending exception held back by PRIMASK/BASEPRI/FAULTMASK: the block
  // hook re-checks the masks until it can be taken.
  core_->mask_watch = e == 0 && nvic_.highest_pending() != 0;
  if (e == 0) return false;
  enter_exception(e, pc());
  return true;
}

// WFI/WFE wake on a pending exception that would preempt if PRIMASK were clear.
bool Machine::wake_condition() {
  const Core& c = *core_;
  const bool faultmask = (c.reg(UC_ARM_REG_FAULTMASK) & 1u) != 0;
  const auto basepri = static_cast<uint8_t>(c.reg(UC_ARM_REG_BASEPRI));
  return nvic_.preempting(nvic_.execution_priority(false, basepri, faultmask)) != 0;
}

void Machine::enter_exception(int exception, uint32_t return_address) {
  Core& c = *core_;
  const uint32_t xpsr = c.reg(UC_ARM_REG_XPSR);
  const uint32_t control = c.reg(UC_ARM_REG_CONTROL);
  const bool handler_mode = (xpsr & 0x1FFu) != 0;
  const bool on_psp = !handler_mode && (control & kControlSpsel) != 0;
  const bool fp_frame = (control & kControlFpca) != 0;
  const uint32_t frame_bytes = fp_frame ? 0x68u : 0x20u;
  const uint32_t sp = c.reg(UC_ARM_REG_SP);
  const bool pad = scs_.stack_align_8() && (sp & 4u) != 0;
  const uint32_t frame = (sp - frame_bytes) & ~(pad ? 4u : 0u);

  uint32_t words[26] = {};
  words[0] = c.reg(UC_ARM_REG_R0);
  words[1] = c.reg(UC_ARM_REG_R1);
  words[2] = c.reg(UC_ARM_REG_R2);
  words[3] = c.reg(UC_ARM_REG_R3);
  words[4] = c.reg(UC_ARM_REG_R12);
  words[5] = c.reg(UC_ARM_REG_LR);
  words[6] = return_address & ~1u;
  words[7] = (xpsr & ~kXpsrAligned) | (pad ? kXpsrAligned : 0u) | kXpsrThumb;
  if (fp_frame) {
    for (int d = 0; d < 8; ++d) {
      uint64_t v = 0;
      uc_reg_read(c.uc, UC_ARM_REG_D0 + d, &v);
      words[8 + 2 * d] = static_cast<uint32_t>(v);
      words[9 + 2 * d] = static_cast<uint32_t>(v >> 32);
    }
    words[24] = c.reg(UC_ARM_REG_FPSCR);
    words[25] = 0;  // reserved
  }
  if (!c.write(frame, words, frame_bytes)) {
    fail("exception " + std::to_string(exception) + " entry: stack frame at " + hex(frame) +
         " is not in RAM (stack overflow?)");
    return;
  }
  c.set_reg(UC_ARM_REG_SP, frame);  // the stack in use (MSP or PSP)
  uint32_t vector = 0;
  const uint32_t vector_address = scs_.vtor() + 4u * static_cast<uint32_t>(exception);
  if (!c.read(vector_address, &vector, 4)) {
    fail("exception " + std::to_string(exception) + ": vector at " + hex(vector_address) + " unreadable");
    return;
  }
  // Thread mode may switch from PSP to MSP here, while SPSEL is still writable.
  c.set_reg(UC_ARM_REG_CONTROL, control & ~(kControlSpsel | kControlFpca));
  c.set_reg(UC_ARM_REG_IPSR, static_cast<uint32_t>(exception));
  c.set_reg(UC_ARM_REG_EPSR, kXpsrThumb);  // IT state cleared, Thumb
  c.set_reg(UC_ARM_REG_LR, 0xFFFFFFE1u | (fp_frame ? 0u : 0x10u) | (handler_mode ? 0u : 0x08u) |
                               (on_psp ? 0x04u : 0u));
  // Writing IPSR does not rebuild QEMU's cached flags; an APSR write does.
  c.set_reg(UC_ARM_REG_APSR_NZCV, xpsr);
  c.set_reg(UC_ARM_REG_PC, vector | 1u);
  nvic_.activate(exception);
  active_stack_.push_back(exception);
  scs_.set_current_exception(exception);
  ++exceptions_taken_;
  event_register_ = true;
}

void Machine::return_from_exception(uint32_t exc_return) {
  Core& c = *core_;
  exc_return |= 1u;
  const uint32_t kind = exc_return & 0xFu;
  if ((exc_return & 0xFFFFFFE0u) != 0xFFFFFFE0u || (kind != 0x1u && kind != 0x9u && kind != 0xDu)) {
    fail("exception return with the invalid EXC_RETURN " + hex(exc_return) + " (INVPC UsageFault not modelled)");
    return;
  }
  if (active_stack_.empty()) {
    fail("exception return " + hex(exc_return) + " with no active exception");
    return;
  }
  const int finished = active_stack_.back();
  active_stack_.pop_back();
  nvic_.deactivate(finished);

  // Tail-chain: a pending exception that would preempt the context we are
  // returning to is entered without unstacking (B1.5.12).
  {
    const bool primask = (c.reg(UC_ARM_REG_PRIMASK) & 1u) != 0;
    const bool faultmask = (c.reg(UC_ARM_REG_FAULTMASK) & 1u) != 0;
    const auto basepri = static_cast<uint8_t>(c.reg(UC_ARM_REG_BASEPRI));
    const int next = nvic_.preempting(nvic_.execution_priority(primask, basepri, faultmask));
    if (next != 0) {
      uint32_t vector = 0;
      const uint32_t vector_address = scs_.vtor() + 4u * static_cast<uint32_t>(next);
      if (!c.read(vector_address, &vector, 4)) {
        fail("exception " + std::to_string(next) + ": vector at " + hex(vector_address) + " unreadable");
        return;
      }
      const uint32_t xpsr = c.reg(UC_ARM_REG_XPSR);
      c.set_reg(UC_ARM_REG_CONTROL, c.reg(UC_ARM_REG_CONTROL) & ~kControlFpca);
      c.set_reg(UC_ARM_REG_IPSR, static_cast<uint32_t>(next));
      c.set_reg(UC_ARM_REG_EPSR, kXpsrThumb);
      c.set_reg(UC_ARM_REG_LR, exc_return);
      c.set_reg(UC_ARM_REG_APSR_NZCV, xpsr);
      c.set_reg(UC_ARM_REG_PC, vector | 1u);
      nvic_.activate(next);
      active_stack_.push_back(next);
      scs_.set_current_exception(next);
      ++exceptions_taken_;
      return;
    }
  }

  const bool to_psp = (exc_return & 0x4u) != 0;
  const bool to_thread = (exc_return & 0x8u) != 0;
  const bool fp_frame = (exc_return & 0x10u) == 0;
  const uint32_t frame = c.reg(to_psp ? UC_ARM_REG_PSP : UC_ARM_REG_MSP);
  const uint32_t frame_bytes = fp_frame ? 0x68u : 0x20u;
  uint32_t words[26] = {};
  if (!c.read(frame, words, frame_bytes)) {
    fail("exception return: stack frame at " + hex(frame) + " is not in RAM");
    return;
  }
  const uint32_t xpsr = words[7];
  const uint32_t new_sp = (frame + frame_bytes) | ((scs_.stack_align_8() && (xpsr & kXpsrAligned)) ? 4u : 0u);
  c.set_reg(UC_ARM_REG_R0, words[0]);
  c.set_reg(UC_ARM_REG_R1, words[1]);
  c.set_reg(UC_ARM_REG_R2, words[2]);
  c.set_reg(UC_ARM_REG_R3, words[3]);
  c.set_reg(UC_ARM_REG_R12, words[4]);
  c.set_reg(UC_ARM_REG_LR, words[5]);
  if (fp_frame) {
    for (int d = 0; d < 8; ++d) {
      const uint64_t v = uint64_t{words[8 + 2 * d]} | (uint64_t{words[9 + 2 * d]} << 32);
      uc_reg_write(c.uc, UC_ARM_REG_D0 + d, &v);
    }
    c.set_reg(UC_ARM_REG_FPSCR, words[24]);
  }
  c.set_reg(to_psp ? UC_ARM_REG_PSP : UC_ARM_REG_MSP, new_sp);
  const uint32_t restored_ipsr = to_thread ? 0u : (xpsr & 0x1FFu);
  if (to_thread != (restored_ipsr == 0)) {
    fail("exception return " + hex(exc_return) + ": stacked IPSR " + std::to_string(xpsr & 0x1FFu) +
         " does not match the return mode (INVPC UsageFault not modelled)");
    return;
  }
  // xPSR (flags, GE, IT, T, IPSR) first: in Thread mode CONTROL.SPSEL can
  // then select the PSP; the APSR write last rebuilds QEMU's cached flags.
  c.set_reg(UC_ARM_REG_XPSR_NZCVQG, (xpsr & ~(kXpsrAligned | 0x1FFu)) | restored_ipsr | kXpsrThumb);
  const uint32_t control = c.reg(UC_ARM_REG_CONTROL) & ~(kControlSpsel | kControlFpca);
  c.set_reg(UC_ARM_REG_CONTROL, control | (to_psp ? kControlSpsel : 0u) | (fp_frame ? kControlFpca : 0u));
  c.set_reg(UC_ARM_REG_APSR_NZCV, xpsr);
  c.set_reg(UC_ARM_REG_PC, words[6] | 1u);
  scs_.set_current_exception(active_stack_.empty() ? 0 : active_stack_.back());
  event_register_ = true;
}

// A synchronous fault: UsageFault when enabled and allowed to preempt,
// otherwise escalated to HardFault with HFSR.FORCED (B1.5.9).
void Machine::raise_fault(uint32_t cfsr_bit, uint32_t return_address, const char* what) {
  const int exec = execution_priority();
  const bool usage_ok = nvic_.enabled(exc::usage_fault) &&
                        nvic_.group_priority(nvic_.priority(exc::usage_fault)) < exec;
  if (!usage_ok && exec <= -1) {
    fail(std::string("lockup: ") + what + " at " + hex(return_address) + " while the HardFault handler runs");
    return;
  }
  scs_.record_fault(cfsr_bit, !usage_ok);
  enter_exception(usage_ok ? exc::usage_fault : exc::hard_fault, return_address);
}

void Machine::handle_semihosting(uint32_t pc_at_bkpt) {
  Core& c = *core_;
  const SemihostResult r = semihosting_.call(c.reg(UC_ARM_REG_R0), c.reg(UC_ARM_REG_R1), c, clock_.now_ps());
  if (!r.ok) {
    fail(r.error + " (BKPT 0xAB at " + hex(pc_at_bkpt) + ")");
    return;
  }
  if (r.exited) {
    state_ = RunState::exited;
    exit_status_ = r.exit_status;
    return;
  }
  c.set_reg(UC_ARM_REG_R0, r.r0);
  c.set_reg(UC_ARM_REG_PC, (pc_at_bkpt + 2u) | 1u);
}

}  // namespace emulators::stm32f4
