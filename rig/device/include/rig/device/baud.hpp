#pragma once
// The line speeds a serial device may be opened at: the standard termios
// rates from 9600 to 921600 baud. Anything else is refused by name rather
// than rounded, so a typo (11520 for 115200) cannot silently open a port
// at a rate the board does not use.
#include <cstdint>
#include <span>

namespace rig::device {

// Every rate open_serial() accepts, ascending.
std::span<const uint32_t> supported_bauds();
bool is_supported_baud(uint32_t baud);

// The order `lgmd-rig probe` tries rates in: the rig's links first (115200),
// then the rates boards and USB-serial adapters commonly default to.
std::span<const uint32_t> probe_bauds();

}  // namespace rig::device
