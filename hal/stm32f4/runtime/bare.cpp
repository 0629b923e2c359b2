// Runtime for a real board without a host: nothing to initialise; an exit or
// a fatal fault parks the core with interrupts off, where a debugger finds it
// (the reason is kept in a variable it can read).
#include "hal/stm32f4/cpu.hpp"
#include "hal/stm32f4/runtime.hpp"

namespace hal::stm32f4::runtime {
namespace {
struct Stopped {
  const char* what;
  uint32_t detail;
};
volatile Stopped stopped_because{nullptr, 0};

[[noreturn]] void park() {
  (void)cpu::irq_save();
  while (true) {
  }
}
}  // namespace

void init() {}

void exit(int status) {
  stopped_because.what = "firmware_main returned";
  stopped_because.detail = static_cast<uint32_t>(status);
  park();
}

void fatal(const char* what, uint32_t detail) {
  stopped_because.what = what;
  stopped_because.detail = detail;
  park();
}

}  // namespace hal::stm32f4::runtime
