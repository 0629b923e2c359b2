// Runtime for a real board without a host: nothing to initialise; an exit or
// a fatal fault parks the core with interrupts off, where a debugger finds it
// (the reason is kept in a variable it can read). It also bounds newlib's heap
// by the image's .heap section (HEAP_BYTES, 0 for firmware): libnosys's
// _sbrk would grow it over the stack without a check.
#include <cerrno>
#include <cstddef>

#include "hal/stm32f4/cpu.hpp"
#include "hal/stm32f4/runtime.hpp"

extern "C" char __heap_start[];
extern "C" char __heap_end[];

extern "C" void* _sbrk(ptrdiff_t increment) {
  static char* top = __heap_start;
  if (increment < 0 ? top + increment < __heap_start : increment > __heap_end - top) {
    errno = ENOMEM;
    return reinterpret_cast<void*>(-1);
  }
  char* const previous = top;
  top += increment;
  return previous;
}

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
