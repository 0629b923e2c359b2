#pragma once
// DWT cycle counter (ARMv7-M ARM C1.8): CTRL.CYCCNTENA and CYCCNT, counting
// core cycles while DEMCR.TRCENA is set. The other DWT counters, the
// comparators and PC sampling are not modelled.
#include <cstdint>
#include <string>

#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace dwt {
constexpr uint32_t kBase = 0xE0001000u;
constexpr uint32_t CTRL = 0x000, CYCCNT = 0x004, LAR = 0xFB0, LSR = 0xFB4;
constexpr uint32_t kCycCntEna = 1u << 0;
constexpr uint32_t kCtrlReset = 0x40000000u;  // NUMCOMP = 4, all counters present
}  // namespace dwt

class Dwt : public Peripheral {
 public:
  explicit Dwt(const SimClock& clock) : clock_(clock) {}
  std::string_view name() const override { return "DWT"; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  // DEMCR.TRCENA gates the whole DWT (the system control model forwards it).
  void set_trace_enabled(bool on);
  uint32_t cyccnt() const;

 private:
  bool counting() const { return trace_enabled_ && (ctrl_ & dwt::kCycCntEna) != 0; }
  void freeze();  // keep the current count as the base

  const SimClock& clock_;
  uint32_t ctrl_ = dwt::kCtrlReset;
  bool trace_enabled_ = false;
  uint32_t base_count_ = 0;
  uint64_t base_cycle_ = 0;
  uint32_t lar_ = 0;
};

}  // namespace emulators::stm32f4
