// hal::host::Channel with rings: messages keep their bytes and order through
// the shared rings, a blocked reader is woken by the doorbell, a closed peer
// is seen, and a reader that never reads makes the writer give up (bounded)
// instead of overwriting. Both ends live in this process (two threads), the
// rings in an anonymous shared mapping, as rig and firmware share a memfd.
#include "hal/host/channel.hpp"

#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <new>
#include <thread>
#include <vector>

using hal::host::Channel;
using hal::host::ChannelRings;
using hal::host::Ring;

namespace {

struct Ends {
  int fd[2] = {-1, -1};
  ChannelRings* rings = nullptr;
  Ends() {
    EXPECT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fd), 0);
    void* p = mmap(nullptr, sizeof(ChannelRings), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    EXPECT_NE(p, MAP_FAILED);
    rings = new (p) ChannelRings();
  }
  ~Ends() {
    for (int f : fd)
      if (f >= 0) close(f);
    munmap(rings, sizeof(ChannelRings));
  }
};

std::vector<uint8_t> message(size_t n, uint8_t seed) {
  std::vector<uint8_t> m(n);
  for (size_t i = 0; i < n; ++i) m[i] = static_cast<uint8_t>(seed + i * 7);
  return m;
}

}  // namespace

TEST(Channel, MessagesKeepBytesAndOrderAcrossTheRingsWrap) {
  Ends e;
  Channel rig(e.fd[0], e.rings, true), port(e.fd[1], e.rings, false);
  ASSERT_TRUE(rig.ringed());
  std::vector<uint8_t> buf(9000);
  // Enough traffic to wrap the 64 KiB ring many times, with odd lengths.
  for (int i = 0; i < 400; ++i) {
    const auto m = message(1 + (i * 977) % 8192, static_cast<uint8_t>(i));
    ASSERT_TRUE(rig.send(m.data(), m.size()));
    ASSERT_TRUE(port.ring_ready());
    const long n = port.recv(buf.data(), buf.size(), 0);
    ASSERT_EQ(n, static_cast<long>(m.size()));
    EXPECT_TRUE(std::equal(m.begin(), m.end(), buf.begin())) << "message " << i;
  }
  EXPECT_FALSE(port.ring_ready());
  EXPECT_EQ(port.recv(buf.data(), buf.size(), 0), -1);  // none waiting
  const auto a = message(5, 1), b = message(6, 2);
  ASSERT_TRUE(port.send(a.data(), a.size()));
  ASSERT_TRUE(port.send(b.data(), b.size()));
  EXPECT_EQ(rig.peek(buf.data(), buf.size()), 5);  // peek does not take it
  EXPECT_EQ(rig.recv(buf.data(), buf.size(), 0), 5);
  EXPECT_EQ(rig.recv(buf.data(), buf.size(), 0), 6);
  EXPECT_TRUE(std::equal(b.begin(), b.end(), buf.begin()));
}

TEST(Channel, BlockedReaderIsWokenByTheDoorbell) {
  Ends e;
  Channel rig(e.fd[0], e.rings, true), port(e.fd[1], e.rings, false);
  const auto m = message(100, 9);
  std::thread writer([&] {
    // Send once the reader has said it blocks (no spin: it blocks at once).
    while (e.rings->to_port.waiting.load() == 0) std::this_thread::yield();
    EXPECT_TRUE(rig.send(m.data(), m.size()));
  });
  std::vector<uint8_t> buf(200);
  const long n = port.recv(buf.data(), buf.size(), 10'000);  // no SpinPolicy: blocks
  writer.join();
  ASSERT_EQ(n, 100);
  EXPECT_TRUE(std::equal(m.begin(), m.end(), buf.begin()));
  EXPECT_EQ(e.rings->to_port.waiting.load(), 0u);
}

TEST(Channel, ClosedPeerIsSeenAfterWhatItSent) {
  Ends e;
  Channel rig(e.fd[0], e.rings, true), port(e.fd[1], e.rings, false);
  const auto m = message(10, 3);
  ASSERT_TRUE(port.send(m.data(), m.size()));
  close(e.fd[1]);
  e.fd[1] = -1;
  std::vector<uint8_t> buf(64);
  EXPECT_EQ(rig.recv(buf.data(), buf.size(), 1000), 10);  // what it sent first
  EXPECT_EQ(rig.recv(buf.data(), buf.size(), 1000), 0);   // then: closed
  EXPECT_FALSE(rig.drain_doorbells());
}

TEST(Channel, TimesOutWhenNothingComes) {
  Ends e;
  Channel port(e.fd[1], e.rings, false);
  std::vector<uint8_t> buf(64);
  EXPECT_EQ(port.recv(buf.data(), buf.size(), 20), -2);
}

TEST(Channel, RefusesWhatDoesNotFitAndAFullRingOfAGoneReader) {
  Ends e;
  Channel rig(e.fd[0], e.rings, true);
  const auto big = message(70'000, 1);
  EXPECT_FALSE(rig.send(big.data(), big.size()));  // larger than a message may be
  const auto m = message(8000, 2);
  size_t sent = 0;
  while (sent * (8000 + 8) + 8008 <= Ring::kBytes) {
    ASSERT_TRUE(rig.send(m.data(), m.size()));
    ++sent;
  }
  close(e.fd[1]);  // the reader goes without reading
  e.fd[1] = -1;
  EXPECT_FALSE(rig.send(m.data(), m.size()));  // full, and nobody will empty it
}
