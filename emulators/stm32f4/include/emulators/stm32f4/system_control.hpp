#pragma once
// The System Control Space at 0xE000E000 (ARMv7-M ARM B3.2, PM0214 4):
// ICTR, SysTick, the NVIC registers (ISER/ICER/ISPR/ICPR/IABR/IPR, STIR),
// the SCB (CPUID, ICSR, VTOR, AIRCR, SCR, CCR, SHPR1-3, SHCSR, CFSR, HFSR,
// MMFAR, BFAR, CPACR), CoreDebug DHCSR/DEMCR, and the FPU's FPCCR, FPCAR,
// FPDSCR. The exception state itself lives in Nvic.
#include <cstdint>
#include <string>

#include "emulators/stm32f4/dwt.hpp"
#include "emulators/stm32f4/nvic.hpp"
#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/systick.hpp"

namespace emulators::stm32f4 {

namespace scs {
constexpr uint32_t kBase = 0xE000E000u;
constexpr uint32_t kSize = 0x1000u;
constexpr uint32_t ICTR = 0x004, ACTLR = 0x008, SYSTICK = 0x010, ISER = 0x100, ICER = 0x180,
                   ISPR = 0x200, ICPR = 0x280, IABR = 0x300, IPR = 0x400, CPUID = 0xD00,
                   ICSR = 0xD04, VTOR = 0xD08, AIRCR = 0xD0C, SCR = 0xD10, CCR = 0xD14,
                   SHPR1 = 0xD18, SHPR2 = 0xD1C, SHPR3 = 0xD20, SHCSR = 0xD24, CFSR = 0xD28,
                   HFSR = 0xD2C, DFSR = 0xD30, MMFAR = 0xD34, BFAR = 0xD38, AFSR = 0xD3C,
                   CPACR = 0xD88, DHCSR = 0xDF0, DEMCR = 0xDFC, STIR = 0xF00, FPCCR = 0xF34,
                   FPCAR = 0xF38, FPDSCR = 0xF3C;
constexpr uint32_t kCpuidCortexM4r0p1 = 0x410FC241u;
constexpr uint32_t kCcrStkAlign = 1u << 9;
constexpr uint32_t kCfsrUndefInstr = 1u << 16;  // UFSR.UNDEFINSTR
constexpr uint32_t kCfsrInvState = 1u << 17;    // UFSR.INVSTATE
constexpr uint32_t kCfsrNoCp = 1u << 19;        // UFSR.NOCP
constexpr uint32_t kCfsrUnaligned = 1u << 24;   // UFSR.UNALIGNED
constexpr uint32_t kCfsrDivByZero = 1u << 25;   // UFSR.DIVBYZERO
constexpr uint32_t kHfsrForced = 1u << 30;
constexpr uint32_t kDemcrTrcEna = 1u << 24;
constexpr uint32_t kFpccrReset = 0xC0000000u;   // ASPEN | LSPEN
}  // namespace scs

class SystemControl : public Peripheral {
 public:
  SystemControl(Nvic& nvic, SysTick& systick, Dwt& dwt)
      : nvic_(nvic), systick_(systick), dwt_(dwt) {}
  void reset();

  std::string_view name() const override { return "SCS (NVIC/SCB/SysTick)"; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  uint32_t vtor() const { return vtor_; }
  bool stack_align_8() const { return (ccr_ & scs::kCcrStkAlign) != 0; }
  // Which of the configurable faults are enabled (SHCSR) for escalation.
  bool fault_enabled(int exception) const { return nvic_.enabled(exception); }
  void record_fault(uint32_t cfsr_bits, bool forced_to_hard_fault);
  void set_current_exception(int exception) { current_exception_ = exception; }
  bool reset_requested() const { return reset_requested_; }

 private:
  bool read_word(uint32_t offset, uint32_t& value, std::string& why);
  bool write_word(uint32_t offset, uint32_t value, std::string& why);
  // SHPR1-3 and IPR are byte-accessible: one priority byte each.
  int priority_slot(uint32_t byte_offset) const;  // exception number, 0 if none

  Nvic& nvic_;
  SysTick& systick_;
  Dwt& dwt_;
  uint32_t vtor_ = 0;
  uint32_t ccr_ = scs::kCcrStkAlign;
  uint32_t cfsr_ = 0;
  uint32_t hfsr_ = 0;
  uint32_t cpacr_ = 0;
  uint32_t demcr_ = 0;
  uint32_t fpccr_ = scs::kFpccrReset;
  uint32_t fpcar_ = 0;
  int current_exception_ = 0;
  bool reset_requested_ = false;
};

}  // namespace emulators::stm32f4
