// The machine with hand-assembled programs: instruction counting, exception
// entry/return (basic and FP frames), priorities and tail-chaining, WFI,
// faults, quanta, and the errors for unmodelled accesses.
#include "emulators/stm32f4/machine.hpp"

#include <gtest/gtest.h>

#include "thumb_program.hpp"

namespace {

using emulators::stm32f4::Machine;
using emulators::stm32f4::RunState;
using stm32f4_test::Program;

constexpr uint64_t kOneSecondUs = 1'000'000;

RunState run(Machine& m, Program& p, uint64_t until_us = kOneSecondUs) {
  m.load(p.image());
  return m.run_until_us(until_us);
}

TEST(Stm32f4Machine, CountsEveryThumbInstructionIncludingThoseAnItBlockSkips) {
  Program p;
  p.label("reset");
  p.movs(2, 100);
  p.label("loop");
  p.subs(2, 1);
  p.cmp(2, 0);
  p.it_eq();
  p.adds(3, 1);  // skipped on 99 of 100 iterations, still one instruction each time
  p.vmov_s_r(1, 2);  // a 32-bit instruction counts once
  p.cmp(2, 0);
  p.bne("loop");
  p.exit_ok();
  Machine m;
  ASSERT_EQ(run(m, p), RunState::exited) << m.error();
  EXPECT_EQ(m.exit_status(), 0);
  EXPECT_EQ(m.instructions(), 1u + 100u * 7u + 3u);
  EXPECT_EQ(m.cycles(), m.instructions());  // one cycle per instruction
  EXPECT_EQ(m.core_hz(), 16'000'000u);      // reset clock: HSI
}

// SysTick every 1 ms at 16 MHz; the main loop sleeps in WFI until the
// handler has counted ten ticks; r2 (stacked on entry) must survive the
// handler's clobbering.
Program systick_program(bool use_wfe = false) {
  Program p;
  p.label("reset");
  p.ldr_const(0, 0xE000E010u);
  p.ldr_const(1, 15999);
  p.str(1, 0, 4);  // LOAD
  p.movs(1, 0);
  p.str(1, 0, 8);  // VAL
  p.movs(1, 7);
  p.str(1, 0, 0);  // ENABLE | TICKINT | CLKSOURCE
  p.ldr_const(5, 0x20000000u);
  p.movs(2, 0x55);
  p.label("loop");
  if (use_wfe) p.wfe();
  else p.wfi();
  p.ldr(3, 5, 0);
  p.cmp(3, 10);
  p.bne("loop");
  p.cmp(2, 0x55);
  p.bne("fail");
  p.exit_ok();
  p.label("fail");
  p.exit_fail();
  p.pool();
  p.label("systick");
  p.ldr_const(0, 0x20000000u);
  p.ldr(1, 0, 0);
  p.adds(1, 1);
  p.str(1, 0, 0);
  p.movs(2, 0);
  p.bx_lr();
  p.pool();
  p.set_vector(15, "systick");
  return p;
}

TEST(Stm32f4Machine, SysTickInterruptsWakeWfiAndReturnRestoresTheFrame) {
  Program p = systick_program();
  Machine m;
  auto image = p.image();
  image.symbols = {{"__stack_bottom", 0x2001F000u}, {"__stack_top", 0x20020000u}};
  m.load(image);
  ASSERT_EQ(m.run_until_us(kOneSecondUs), RunState::exited) << m.error();
  // The main loop uses no stack; each SysTick entry pushes one 8-word frame.
  EXPECT_EQ(m.stack_bytes(), 4096u);
  EXPECT_EQ(m.stack_high_water_bytes(), 32u);
  EXPECT_EQ(m.exit_status(), 0);
  EXPECT_EQ(m.exceptions_taken(), 10u);
  // The tenth tick is at 10 ms (16000 cycles each); exit follows within a few instructions.
  EXPECT_GE(m.now_ps(), 10'000'000'000ull);
  EXPECT_LE(m.now_ps(), 10'010'000'000ull);
  // Sleeping skipped the time: nearly all cycles were asleep.
  EXPECT_GT(m.sleep_cycles(), 159'000u);
  EXPECT_LT(m.instructions(), 1000u);
}

// WFE comes back from Unicorn as an invalid instruction with PC past it; it
// sleeps the same way, except that the event register set by each exception
// return lets one WFE fall through.
TEST(Stm32f4Machine, WfeSleepsUntilTheNextInterruptToo) {
  Program p = systick_program(true);
  Machine m;
  ASSERT_EQ(run(m, p), RunState::exited) << m.error();
  EXPECT_EQ(m.exit_status(), 0);
  EXPECT_EQ(m.exceptions_taken(), 10u);
  EXPECT_GE(m.now_ps(), 10'000'000'000ull);
  EXPECT_LE(m.now_ps(), 10'010'000'000ull);
  EXPECT_GT(m.sleep_cycles(), 159'000u);
}

TEST(Stm32f4Machine, RunningInQuantaGivesTheSameRunAsOneGo) {
  Program a = systick_program();
  Machine whole;
  ASSERT_EQ(run(whole, a), RunState::exited) << whole.error();
  Program b = systick_program();
  Machine quanta;
  quanta.load(b.image());
  uint64_t t_us = 0;
  RunState st = RunState::running;
  while (st == RunState::running && t_us < kOneSecondUs) {
    t_us += 37;
    st = quanta.run_until_us(t_us);
    if (st == RunState::running) {
      EXPECT_GE(quanta.now_ps(), t_us * 1'000'000);
    }
  }
  ASSERT_EQ(st, RunState::exited) << quanta.error();
  EXPECT_EQ(quanta.instructions(), whole.instructions());
  EXPECT_EQ(quanta.cycles(), whole.cycles());
  EXPECT_EQ(quanta.now_ps(), whole.now_ps());
}

TEST(Stm32f4Machine, RunUntilStopsAtTheGrantedTime) {
  Program p;
  p.label("reset");
  p.label("spin");
  p.b("spin");
  Machine m;
  ASSERT_EQ(run(m, p, 250), RunState::running) << m.error();
  // Stops before the first block at or past 250 us (4000 cycles at 16 MHz).
  EXPECT_EQ(m.cycles(), 4000u);
  EXPECT_EQ(m.now_ps(), 250'000'000u);
}

TEST(Stm32f4Machine, FloatingPointContextIsStackedAndRestoredAroundAHandler) {
  Program p;
  p.label("reset");
  p.ldr_const(0, 0x1234u);
  p.vmov_s_r(0, 0);  // S0 = 0x1234: sets CONTROL.FPCA
  p.ldr_const(1, 0xE000ED04u);
  p.ldr_const(2, 1u << 26);
  p.str(2, 1, 0);  // ICSR.PENDSTSET: SysTick pending now
  p.isb();
  p.vmov_r_s(1, 0);
  p.ldr_const(2, 0x1234u);
  p.cmp_r(1, 2);
  p.bne("fail");
  p.ldr_const(0, 0x20000000u);
  p.ldr(1, 0, 0);
  p.cmp(1, 1);  // the handler ran once
  p.bne("fail");
  p.exit_ok();
  p.label("fail");
  p.exit_fail();
  p.pool();
  p.label("systick");
  p.movs(3, 0);
  p.vmov_s_r(0, 3);  // clobber S0 inside the handler
  p.ldr_const(0, 0x20000000u);
  p.movs(1, 1);
  p.str(1, 0, 0);
  p.bx_lr();
  p.pool();
  p.set_vector(15, "systick");
  Machine m;
  ASSERT_EQ(run(m, p), RunState::exited) << m.error();
  EXPECT_EQ(m.exit_status(), 0);
  EXPECT_EQ(m.exceptions_taken(), 1u);
}

// IRQ0 (priority 0x80) and IRQ1 (0x40) pended under PRIMASK: when CPSIE
// unmasks them, IRQ1 runs first and IRQ0 follows by tail-chaining. Each
// handler shifts its digit into a log word.
TEST(Stm32f4Machine, PendingInterruptsRunInPriorityOrderOnceUnmasked) {
  Program p;
  p.label("reset");
  p.cpsid_i();
  p.ldr_const(0, 0xE000E400u);
  p.ldr_const(1, 0x00004080u);
  p.str(1, 0, 0);  // IPR0: IRQ0 0x80, IRQ1 0x40
  p.ldr_const(0, 0xE000E100u);
  p.movs(1, 3);
  p.str(1, 0, 0);  // ISER0
  p.ldr_const(0, 0xE000E200u);
  p.str(1, 0, 0);  // ISPR0
  p.isb();
  p.ldr_const(5, 0x20000000u);
  p.ldr(3, 5, 0);
  p.cmp(3, 0);  // nothing ran while masked
  p.bne("fail");
  p.cpsie_i();
  p.isb();
  p.ldr(3, 5, 0);
  p.cmp(3, 0x21);
  p.bne("fail");
  p.exit_ok();
  p.label("fail");
  p.exit_fail();
  p.pool();
  for (int irq = 0; irq < 2; ++irq) {
    p.label("irq" + std::to_string(irq));
    p.ldr_const(0, 0x20000000u);
    p.ldr(1, 0, 0);
    p.lsls(1, 1, 4);
    p.adds(1, irq + 1);
    p.str(1, 0, 0);
    p.bx_lr();
    p.pool();
    p.set_vector(16 + irq, "irq" + std::to_string(irq));
  }
  Machine m;
  ASSERT_EQ(run(m, p), RunState::exited) << m.error();
  EXPECT_EQ(m.exit_status(), 0);
  EXPECT_EQ(m.exceptions_taken(), 2u);
}

// SVC enters its handler and returns after the SVC; under PRIMASK it cannot
// preempt and escalates to HardFault.
TEST(Stm32f4Machine, SvcRunsItsHandlerOrEscalatesWhenMasked) {
  for (bool masked : {false, true}) {
    Program p;
    p.label("reset");
    if (masked) p.cpsid_i();
    p.movs(4, 0);
    p.svc(0);
    p.cmp(4, 1);  // the handler set r4 = 1 (callee-saved: not in the frame)
    p.bne("fail");
    p.exit_ok();
    p.label("fail");
    p.exit_fail();
    p.pool();
    p.label("svc");
    p.movs(4, 1);
    p.bx_lr();
    p.label("hardfault");
    p.movs(0, 0x18);
    p.ldr_const(1, 0x20024);  // a third reason: exit status 1, told apart by the state below
    p.bkpt_semihost();
    p.pool();
    p.set_vector(11, "svc");
    p.set_vector(3, "hardfault");
    Machine m;
    ASSERT_EQ(run(m, p), RunState::exited) << m.error();
    EXPECT_EQ(m.exit_status(), masked ? 1 : 0);
    EXPECT_EQ(m.exceptions_taken(), 1u);
    uint32_t hfsr = 0;
    std::string why;
    ASSERT_TRUE(m.system_control().read(emulators::stm32f4::scs::HFSR, 4, hfsr, why));
    EXPECT_EQ(hfsr != 0, masked);
  }
}

TEST(Stm32f4Machine, UndefinedInstructionEscalatesToHardFaultWithUndefInstr) {
  Program p;
  p.label("reset");
  p.udf();
  p.exit_fail();  // never reached
  p.pool();
  p.label("hardfault");
  p.ldr_const(0, 0xE000ED28u);  // CFSR
  p.ldr(1, 0, 0);
  p.ldr_const(2, 1u << 16);     // UFSR.UNDEFINSTR
  p.cmp_r(1, 2);
  p.bne("fail");
  p.ldr_const(0, 0xE000ED2Cu);  // HFSR
  p.ldr(1, 0, 0);
  p.ldr_const(2, 1u << 30);     // FORCED
  p.cmp_r(1, 2);
  p.bne("fail");
  p.exit_ok();
  p.label("fail");
  p.exit_fail();
  p.pool();
  p.set_vector(3, "hardfault");
  Machine m;
  ASSERT_EQ(run(m, p), RunState::exited) << m.error();
  EXPECT_EQ(m.exit_status(), 0);
}

std::string error_of(uint32_t address, bool write, bool exact_pc = false) {
  Program p;
  p.label("reset");
  p.ldr_const(0, address);
  if (write) p.str(1, 0, 0);
  else p.ldr(1, 0, 0);
  p.exit_ok();
  emulators::stm32f4::MachineConfig cfg;
  cfg.exact_pc = exact_pc;
  Machine m(cfg);
  EXPECT_EQ(run(m, p), RunState::error);
  return m.error();
}

TEST(Stm32f4Machine, AnUnmodelledPeripheralStopsTheRunNamingIt) {
  const std::string e = error_of(0x40000000u, false);
  EXPECT_NE(e.find("read of 0x40000000"), std::string::npos) << e;
  EXPECT_NE(e.find("TIM2"), std::string::npos) << e;
  EXPECT_NE(e.find("not modelled"), std::string::npos) << e;
  EXPECT_NE(e.find("0x08000200"), std::string::npos) << e;  // the block holding the access
  const std::string w = error_of(0x40000000u, true);
  EXPECT_NE(w.find("write to 0x40000000"), std::string::npos) << w;
}

TEST(Stm32f4Machine, ExactPcNamesTheInstruction) {
  const std::string e = error_of(0x40000000u, false, true);
  EXPECT_NE(e.find("at PC 0x08000202"), std::string::npos) << e;  // the LDR after the literal load
}

TEST(Stm32f4Machine, AReservedAddressIsNoPeripheral) {
  const std::string e = error_of(0x40007800u, false);
  EXPECT_NE(e.find("no peripheral"), std::string::npos) << e;
  const std::string u = error_of(0x30000000u, true);
  EXPECT_NE(u.find("write to 0x30000000"), std::string::npos) << u;
  EXPECT_NE(u.find("no peripheral"), std::string::npos) << u;
}

TEST(Stm32f4Machine, AnUnmodelledRegisterOfAModelledPeripheralNamesThePeripheral) {
  const std::string e = error_of(0x40011000u + 0x40u, false);  // USART1 + 0x40
  EXPECT_NE(e.find("USART1"), std::string::npos) << e;
  EXPECT_NE(e.find("offset 0x040"), std::string::npos) << e;
}

TEST(Stm32f4Machine, FlashIsReadOnlyToTheCore) {
  const std::string e = error_of(0x08000000u, true);
  EXPECT_NE(e.find("main flash"), std::string::npos) << e;
  EXPECT_NE(e.find("read-only"), std::string::npos) << e;
}

TEST(Stm32f4Machine, AbsentBlocksReadZeroAndCountAccesses) {
  Program p;
  p.label("reset");
  p.ldr_const(0, 0x40005400u);
  p.ldr(1, 0, 0);
  p.str(1, 0, 4);
  p.cmp(1, 0);
  p.bne("fail");
  p.exit_ok();
  p.label("fail");
  p.exit_fail();
  emulators::stm32f4::MachineConfig cfg;
  cfg.absent = {"I2C1"};
  Machine m(cfg);
  ASSERT_EQ(run(m, p), RunState::exited) << m.error();
  ASSERT_EQ(m.absent_peripherals().size(), 1u);
  EXPECT_EQ(m.absent_peripherals()[0]->reads(), 1u);
  EXPECT_EQ(m.absent_peripherals()[0]->writes(), 1u);
  EXPECT_THROW(Machine(emulators::stm32f4::MachineConfig{8'000'000, {"I2C9"}}), std::runtime_error);
}

}  // namespace

namespace {

// A debugger's read: what the program stored in SRAM and CCM, and flash; no
// peripheral register (a read there could change the model's state).
TEST(Stm32f4Machine, ReadMemoryReadsRamAndFlashButNoPeripheral) {
  Program p;
  p.label("reset");
  p.ldr_const(0, 0x20001000u);
  p.ldr_const(1, 0xC0FFEE11u);
  p.str(1, 0, 0);
  p.ldr_const(0, 0x10000100u);
  p.ldr_const(1, 0x12345678u);
  p.str(1, 0, 4);
  p.exit_ok();
  Machine m;
  ASSERT_EQ(run(m, p), RunState::exited) << m.error();
  uint32_t v = 0;
  ASSERT_TRUE(m.read_memory(0x20001000u, &v, 4));
  EXPECT_EQ(v, 0xC0FFEE11u);
  ASSERT_TRUE(m.read_memory(0x10000104u, &v, 4));
  EXPECT_EQ(v, 0x12345678u);
  ASSERT_TRUE(m.read_memory(0x08000000u, &v, 4));  // the vector table's initial SP
  EXPECT_NE(v, 0u);
  EXPECT_FALSE(m.read_memory(0x40011000u, &v, 4));  // USART1
  EXPECT_FALSE(m.read_memory(0x3FFFFFFEu, &v, 4));  // runs into peripheral space
  EXPECT_FALSE(m.read_memory(0x30000000u, &v, 4));  // nothing mapped
}

}  // namespace
