// Firmware on this port has no heap. Every class with a virtual destructor
// (all of hal::) makes the compiler emit a deleting destructor that calls
// operator delete; libstdc++'s would drag newlib's malloc and free into every
// image although nothing is ever deleted. These replacements are never
// reached by correct firmware; reaching one is a fault, and it is reported.
#include <cstddef>

#include "hal/stm32f4/runtime.hpp"

void operator delete(void* p) noexcept {
  hal::stm32f4::runtime::fatal("operator delete on a board without a heap",
                               static_cast<uint32_t>(reinterpret_cast<uintptr_t>(p)));
}

void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
