// The host port without a rig (free-running real-time mode, no
// --lockstep-fd): the echo firmware on a PTY answers what it is sent, and
// keeps the line raw. Only the bytes are checked, never the timing (wall
// time is not simulated time); the wait for them is bounded.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rig/process/pty_pair.hpp"

extern char** environ;

TEST(FreeRunning, TheEchoFirmwareAnswersOnItsPtyWithoutARig) {
  std::string error;
  auto pty = rig::process::PtyPair::open(error);
  ASSERT_NE(pty, nullptr) << error;
  const std::string usart = "--usart1=" + pty->slave_path() + ":115200";
  const char* argv[] = {ECHO_FIRMWARE, usart.c_str(), "--speed=1", nullptr};
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, ECHO_FIRMWARE, nullptr, nullptr, const_cast<char**>(argv), environ), 0);

  std::vector<uint8_t> sent = {0x00, 0x03, 0x04, '\r', '\n', 0x11, 0x13, 0x7F, 0xFF, 'o', 'k'};
  ASSERT_TRUE(pty->write(sent.data(), sent.size(), 5000));
  std::vector<uint8_t> back(sent.size());
  size_t got = 0;
  const bool ok = pty->read_exact(back.data(), back.size(), 10000, got);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(ok) << "only " << got << " of " << sent.size() << " bytes came back";
  EXPECT_EQ(back, sent);
}
