// The run loop: advance the time-driven models, deliver exceptions between
// blocks, run the core up to the next event, and turn what stopped it
// (block hook, exception exit, BKPT, WFI/WFE, a fault) into the next step.
#include "machine_core.hpp"

namespace emulators::stm32f4 {

namespace {
constexpr uint16_t kWfi = 0xBF30, kWfe = 0xBF20, kYield = 0xBF10, kSemihostBkpt = 0xBEAB;
}  // namespace

RunState Machine::run_until_ps(uint64_t t_ps) {
  if (!loaded_) {
    fail("run before an image was loaded");
    return state_;
  }
  Core& c = *core_;
  while (state_ == RunState::running) {
    advance_models();
    if (scs_.reset_requested()) {
      state_ = RunState::reset_requested;
      break;
    }
    if (try_take_exception()) {
      sleeping_ = false;
      continue;  // a higher-priority exception may preempt the entry at once
    }
    if (state_ != RunState::running) break;
    if (clock_.now_ps() >= t_ps) break;
    if (sleeping_) {
      if (wake_condition()) {
        sleeping_ = false;  // with PRIMASK set the core resumes after WFI without the handler
        continue;
      }
      const uint64_t next = std::min(next_event_ps(), t_ps);
      uint64_t target_cycle = clock_.cycle_at_or_after(next);
      const uint64_t st = systick_.next_event_cycle();
      if (st != kNever) target_cycle = std::min(target_cycle, st);
      if (target_cycle <= clock_.cycles()) target_cycle = clock_.cycles() + 1;
      sleep_cycles_ += target_cycle - clock_.cycles();
      clock_.advance_to_cycle(target_cycle);
      continue;
    }
    c.stop_cycle_target = clock_.cycle_at_or_after(t_ps);
    recompute_stop();
    c.dirty = false;
    execute_slice();
  }
  return state_;
}

void Machine::execute_slice() {
  Core& c = *core_;
  c.interrupt = -1;
  c.stopped_by_block_hook = false;
  c.block_pending = 0;
  const uint32_t start = pc();
  ++core_starts_;
  const uc_err err = uc_emu_start(c.uc, start | 1u, 0xFFFFFFFFull, 0, 0);
  // The last block ran (a block hook stop discards the block before it runs).
  if (c.profiling && c.block_pending != 0) c.profile[c.last_block] += c.block_pending;
  instructions_ += c.block_pending;
  clock_.add_cycles(c.block_pending);
  c.block_pending = 0;
  if (state_ != RunState::running) return;  // an access error was recorded

  const uint32_t now_pc = pc();
  auto halfword = [&](uint32_t a) {
    uint16_t hw = 0;
    c.read(a, &hw, 2);
    return hw;
  };
  if (c.interrupt >= 0) {
    const auto intno = static_cast<uint32_t>(c.interrupt);
    switch (intno) {
      case kExcpExceptionExit: return_from_exception(now_pc); return;
      case kExcpBkpt: {
        const uint16_t insn = halfword(now_pc);
        if (insn == kSemihostBkpt) {
          handle_semihosting(now_pc);
        } else {
          fail("BKPT #" + std::to_string(insn & 0xFFu) + " at " + hex(now_pc) + " (no debugger attached)");
        }
        return;
      }
      case kExcpSwi:
        // PC is past the SVC: the return address. An SVC that cannot preempt
        // (masked, or inside a handler of equal or higher priority)
        // escalates to HardFault (ARMv7-M B1.5.4).
        if (nvic_.group_priority(nvic_.priority(exc::svcall)) < execution_priority()) {
          nvic_.set_pending(exc::svcall);
        } else {
          scs_.record_fault(0, true);
          enter_exception(exc::hard_fault, now_pc);
        }
        return;
      case kExcpUdef: raise_fault(scs::kCfsrUndefInstr, now_pc, "undefined instruction"); return;
      case kExcpInvState: raise_fault(scs::kCfsrInvState, now_pc, "invalid state"); return;
      case kExcpNoCp: raise_fault(scs::kCfsrNoCp, now_pc, "coprocessor access"); return;
      case kExcpUnaligned: raise_fault(scs::kCfsrUnaligned, now_pc, "unaligned access"); return;
      default:
        fail("CPU exception " + std::to_string(intno) + " (QEMU number) at " + hex(now_pc) + " is not modelled");
        return;
    }
  }
  if (err == UC_ERR_INSN_INVALID) {
    // WFE and YIELD come back this way with PC past them; UDF with PC on it.
    const uint16_t before = halfword(now_pc - 2);
    if (before == kWfe) {
      if (event_register_) event_register_ = false;
      else sleeping_ = true;
      return;
    }
    if (before == kYield) return;
    raise_fault(scs::kCfsrUndefInstr, now_pc, "undefined instruction");
    return;
  }
  if (err != UC_ERR_OK) {
    if (state_ == RunState::running) {
      fail(std::string("CPU stopped: ") + uc_strerror(err) + " near PC " + hex(now_pc) + " (block from " +
           hex(c.last_block) + ")");
    }
    return;
  }
  if (c.stopped_by_block_hook) return;
  // WFI returns normally with PC past it (16- or 32-bit encoding).
  if (halfword(now_pc - 2) == kWfi || (halfword(now_pc - 4) == 0xF3AFu && halfword(now_pc - 2) == 0x8003u)) {
    sleeping_ = true;
    return;
  }
  fail("CPU stopped for no known reason at " + hex(now_pc));
}

}  // namespace emulators::stm32f4
