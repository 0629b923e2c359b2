// Runtime for QEMU (-semihosting-config enable=on,target=native) or a debug
// probe: newlib's rdimon routes stdio to the host and exit() ends the
// session with the firmware's status (SYS_EXIT_EXTENDED).
#include <cstdio>
#include <cstdlib>

#include "hal/stm32f4/runtime.hpp"

extern "C" void initialise_monitor_handles(void);

namespace hal::stm32f4::runtime {

// Exit status for a fault, distinct from the small statuses firmware returns.
constexpr int kFatalStatus = 70;

void init() { initialise_monitor_handles(); }

void exit(int status) {
  std::fflush(stdout);
  std::exit(status);
}

void fatal(const char* what, uint32_t detail) {
  std::fprintf(stderr, "board: fatal: %s (0x%08lx)\n", what, static_cast<unsigned long>(detail));
  std::exit(kFatalStatus);
}

}  // namespace hal::stm32f4::runtime
