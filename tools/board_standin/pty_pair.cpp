#include "pty_pair.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace board_standin {

bool open_pty(uint8_t usart, Pty& p, std::string& error) {
  p.usart = usart;
  p.master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (p.master < 0 || grantpt(p.master) != 0 || unlockpt(p.master) != 0) {
    error = std::string("USART") + std::to_string(usart) + ": no PTY (" + std::strerror(errno) + ")";
    return false;
  }
  const char* name = ptsname(p.master);
  if (name == nullptr) {
    error = std::string("USART") + std::to_string(usart) + ": ptsname failed";
    return false;
  }
  p.path = name;
  p.slave = open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  termios t{};
  if (p.slave < 0 || tcgetattr(p.slave, &t) != 0) {
    error = p.path + ": " + std::strerror(errno);
    return false;
  }
  cfmakeraw(&t);  // a UART passes every byte as it is
  if (tcsetattr(p.slave, TCSANOW, &t) != 0) {
    error = p.path + ": raw mode: " + std::strerror(errno);
    return false;
  }
  return true;
}

void close_pty(Pty& p) {
  if (p.master >= 0) close(p.master);
  if (p.slave >= 0) close(p.slave);
  p.master = p.slave = -1;
}

}  // namespace board_standin
