#pragma once
// One USART's PTY for stm32f4-standin: the master is the board's end
// (non-blocking), the slave is what the rig opens as the board's serial
// device. The slave also stays open here, so that the master neither reads
// EIO nor loses its buffer while the rig has the device closed. Its own
// file because <termios.h> defines names (CR1, ...) that the emulator's
// register maps use.
#include <cstdint>
#include <string>

namespace board_standin {

struct Pty {
  uint8_t usart = 0;
  int master = -1;
  int slave = -1;
  std::string path;  // the slave's /dev/pts/N
  uint64_t bytes_in = 0, bytes_out = 0, bytes_dropped = 0;
};

// Opens a PTY pair with the slave in raw mode; false with `error` naming the USART.
bool open_pty(uint8_t usart, Pty& p, std::string& error);
void close_pty(Pty& p);

}  // namespace board_standin
