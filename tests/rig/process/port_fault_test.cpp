// The port's side of a broken lockstep, driven by hand over the socket: a
// grant that names bytes which never arrive, and one that goes back in
// sequence, each end in a Fault naming what went wrong and exit status 3.
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocols/lockstep.hpp"
#include "rig/process/pty_pair.hpp"

extern char** environ;

namespace ls = protocols::lockstep;

namespace {

struct Port {
  pid_t pid = -1;
  int fd = -1;  // our end of the lockstep socket
  std::unique_ptr<rig::process::PtyPair> pty;
};

Port start_port() {
  Port p;
  std::string error;
  p.pty = rig::process::PtyPair::open(error);
  int sv[2];
  if (!p.pty || socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv) != 0) return p;
  fcntl(sv[0], F_SETFD, FD_CLOEXEC);
  const std::string lockstep = "--lockstep-fd=" + std::to_string(sv[1]);
  const std::string usart = "--usart1=" + p.pty->slave_path();
  const char* argv[] = {ECHO_FIRMWARE, lockstep.c_str(), usart.c_str(), "--rx-timeout-ms=200", nullptr};
  if (posix_spawn(&p.pid, ECHO_FIRMWARE, nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    p.pid = -1;
  close(sv[1]);
  p.fd = sv[0];
  return p;
}

std::vector<uint8_t> receive(int fd) {
  std::vector<uint8_t> buf(ls::kMaxPacketBytes);
  pollfd pfd{fd, POLLIN, 0};
  if (poll(&pfd, 1, 10000) <= 0) return {};
  const ssize_t n = recv(fd, buf.data(), buf.size(), 0);
  buf.resize(n > 0 ? static_cast<size_t>(n) : 0);
  return buf;
}

void send_grant(int fd, const ls::Grant& g) {
  std::vector<uint8_t> buf(ls::kMaxPacketBytes);
  buf.resize(ls::encode(g, buf.data(), buf.size()));
  ASSERT_EQ(send(fd, buf.data(), buf.size(), 0), static_cast<ssize_t>(buf.size()));
}

void expect_fault_and_exit_3(Port& p, ls::FaultCode code, const std::string& text) {
  const std::vector<uint8_t> packet = receive(p.fd);
  ls::Fault f;
  ASSERT_TRUE(ls::decode(packet.data(), packet.size(), f).ok()) << "expected a Fault";
  EXPECT_EQ(f.code, code);
  const std::string got(f.text, f.text_bytes);
  EXPECT_NE(got.find(text), std::string::npos) << got;
  int status = 0;
  ASSERT_EQ(waitpid(p.pid, &status, 0), p.pid);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  close(p.fd);
}

}  // namespace

TEST(PortFault, BytesTheGrantNamesThatNeverArrive) {
  Port p = start_port();
  ASSERT_GT(p.pid, 0);
  ls::Hello hello;
  const auto first = receive(p.fd);
  ASSERT_TRUE(ls::decode(first.data(), first.size(), hello).ok());
  EXPECT_EQ(hello.pid, static_cast<uint32_t>(p.pid));
  ls::Grant g;
  g.sequence = 1;
  g.end_us = 1000;
  g.n_rx_runs = 1;
  g.rx_runs[0] = {1, 5, 86805, 100};  // 5 bytes on USART1, none written
  send_grant(p.fd, g);
  expect_fault_and_exit_3(p, ls::FaultCode::rx_timeout,
                          "grant #1: usart1: rx run 0 names 5 bytes, 0 arrived (timeout)");
}

TEST(PortFault, AGrantOutOfSequence) {
  Port p = start_port();
  ASSERT_GT(p.pid, 0);
  receive(p.fd);  // Hello
  ls::Grant g;
  g.sequence = 1;
  g.end_us = 1000;
  send_grant(p.fd, g);
  ls::Done d;
  const auto done = receive(p.fd);
  ASSERT_TRUE(ls::decode(done.data(), done.size(), d).ok());
  EXPECT_EQ(d.sequence, 1u);
  EXPECT_EQ(d.now_us, 1000u);
  g.sequence = 3;
  g.end_us = 2000;
  send_grant(p.fd, g);
  expect_fault_and_exit_3(p, ls::FaultCode::out_of_order, "grant #3 (end 2000 us) after #1");
}
