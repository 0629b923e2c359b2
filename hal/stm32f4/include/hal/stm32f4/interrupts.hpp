#pragma once
// Connects the vector table's handlers to a Board (entry/interrupts.cpp).
#include <cstdint>

namespace hal::stm32f4 {

class Board;
void route_interrupts(Board& board);

// Interrupts that fired without a handler (each is then disabled).
extern volatile uint32_t unexpected_interrupts;

}  // namespace hal::stm32f4
