#pragma once
// What happens around firmware_main(), chosen per image at link time
// (rig_board_image): the bare runtime for a real board (no host attached:
// firmware_main never returns; a fault stops the core for the debugger or
// the watchdog), or the semihosting runtime for QEMU and a debug probe
// (stdout/stderr and exit status through the host, --specs=rdimon.specs).
#include <cstdint>

namespace hal::stm32f4::runtime {

void init();
[[noreturn]] void exit(int status);
// A fault the port cannot recover from (HardFault, a returned main()).
[[noreturn]] void fatal(const char* what, uint32_t detail);

}  // namespace hal::stm32f4::runtime
