#pragma once
// What the FcDeviceEndpoint tests stand for the board with: a PTY pair per
// USART (the board's end is the master, the rig opens the slave's path).
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>

#include "rig/endpoint/fc_device_endpoint.hpp"

namespace rig::endpoint::testing {

// A PTY pair: the board's end (master) and the device path the rig opens.
struct Pty {
  int master = -1, slave = -1;
  std::string path;
  Pty() {
    char name[128];
    termios raw{};
    cfmakeraw(&raw);
    EXPECT_EQ(openpty(&master, &slave, name, &raw, nullptr), 0);
    path = name;
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  ~Pty() {
    if (master >= 0) close(master);
    if (slave >= 0) close(slave);
  }
};

inline FcDeviceWiring wiring(const std::string& link, const std::string& console, const std::string& iface) {
  FcDeviceWiring w;
  w.link_path = link;
  w.console_path = console;
  w.can_interface = iface;
  return w;
}

}  // namespace rig::endpoint::testing
