// hal/host/src/host_clock.cpp: the firmware's side of lockstep, driven by a
// test standing in for the rig on the other end of a socketpair (plain
// packets): Hello, grants, Dones at the granted end, BusTime, the stop flag,
// and a Fault for a grant out of sequence. Simulated time only: the clock
// moves when the firmware sleeps or a transaction advances it.
#include "host_clock.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

namespace {

namespace ls = protocols::lockstep;

// The rig's end: sends and receives whole lockstep packets.
class RigEnd {
 public:
  explicit RigEnd(int fd) : fd_(fd) {}
  ~RigEnd() { ::close(fd_); }
  template <typename M>
  void send(const M& m) {
    uint8_t buf[ls::kMaxPacketBytes];
    const size_t n = ls::encode(m, buf, sizeof buf);
    ASSERT_GT(n, 0u);
    ASSERT_EQ(::send(fd_, buf, n, 0), static_cast<ssize_t>(n));
  }
  void send_shutdown() {
    uint8_t buf[ls::kMaxPacketBytes];
    const size_t n = ls::encode_shutdown(buf, sizeof buf);
    ASSERT_EQ(::send(fd_, buf, n, 0), static_cast<ssize_t>(n));
  }
  // The next packet's type and bytes.
  ls::MessageType recv(std::vector<uint8_t>& packet) {
    packet.resize(ls::kMaxPacketBytes);
    const ssize_t n = ::recv(fd_, packet.data(), packet.size(), 0);
    EXPECT_GT(n, 0) << "the firmware side closed";
    packet.resize(n > 0 ? static_cast<size_t>(n) : 0);
    ls::MessageType t{};
    ls::peek_type(packet.data(), packet.size(), t);
    return t;
  }
  template <typename M>
  M expect(ls::MessageType type) {
    std::vector<uint8_t> p;
    EXPECT_EQ(recv(p), type);
    M m{};
    EXPECT_TRUE(ls::decode(p.data(), p.size(), m).ok());
    return m;
  }

 private:
  int fd_;
};

ls::Grant grant(uint32_t seq, ls::TimeUs end_us) {
  ls::Grant g;
  g.sequence = seq;
  g.end_us = end_us;
  return g;
}

struct Pair {
  int rig = -1, firmware = -1;
  Pair() {
    int fds[2];
    EXPECT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
    rig = fds[0];
    firmware = fds[1];
  }
};

TEST(HostClock, HelloThenTimeMovesOnlyBySleepsAndEachGrantEndSendsItsDone) {
  Pair p;
  RigEnd rig(p.rig);
  std::vector<ls::TimeUs> seen;
  std::thread firmware([&] {
    hal::host::HostClock clock(p.firmware, 1.0, 7);
    ASSERT_TRUE(clock.start());
    seen.push_back(clock.now_us());  // 0: nothing has slept yet
    clock.sleep_until_us(400);
    seen.push_back(clock.now_us());
    clock.advance_us(100);  // a blocking transaction took 100 us
    seen.push_back(clock.now_us());
    clock.sleep_until_us(1500);  // crosses the end of grant #1 (1000 us)
    seen.push_back(clock.now_us());
    clock.finish();
    ::close(p.firmware);
  });
  const auto hello = rig.expect<ls::Hello>(ls::MessageType::hello);
  EXPECT_EQ(hello.node_id, 7);
  EXPECT_EQ(hello.pid, static_cast<uint32_t>(::getpid()));
  rig.send(grant(1, 1000));
  const auto d1 = rig.expect<ls::Done>(ls::MessageType::done);
  EXPECT_EQ(d1.sequence, 1u);
  EXPECT_EQ(d1.now_us, 1000u);  // the Done says the granted end, not the sleep's target
  EXPECT_EQ(d1.flags & ls::kDoneStopping, 0);
  rig.send(grant(2, 2000));
  const auto d2 = rig.expect<ls::Done>(ls::MessageType::done);
  EXPECT_EQ(d2.sequence, 2u);
  EXPECT_EQ(d2.now_us, 2000u);  // finish() runs the open grant out
  EXPECT_NE(d2.flags & ls::kDoneStopping, 0);
  firmware.join();
  EXPECT_EQ(seen, (std::vector<ls::TimeUs>{0, 400, 500, 1500}));
}

TEST(HostClock, BusTimeCarriesTheSimulatedStartOfATransaction) {
  Pair p;
  RigEnd rig(p.rig);
  std::thread firmware([&] {
    hal::host::HostClock clock(p.firmware, 1.0, 1);
    ASSERT_TRUE(clock.start());
    clock.sleep_until_us(250);
    clock.stamp_bus_request();
    clock.finish();
    ::close(p.firmware);
  });
  rig.expect<ls::Hello>(ls::MessageType::hello);
  rig.send(grant(1, 1000));
  EXPECT_EQ(rig.expect<ls::BusTime>(ls::MessageType::bus_time).now_us, 250u);
  EXPECT_EQ(rig.expect<ls::Done>(ls::MessageType::done).sequence, 1u);
  firmware.join();
}

TEST(HostClock, AGrantOutOfSequenceIsAFaultNamingBothGrants) {
  Pair p;
  RigEnd rig(p.rig);
  bool faulted = false;
  std::string text;
  std::thread firmware([&] {
    hal::host::HostClock clock(p.firmware, 1.0, 1);
    ASSERT_TRUE(clock.start());
    clock.sleep_until_us(1500);  // Done #1, then the bad grant
    faulted = clock.faulted();
    text = clock.fault_text();
    ::close(p.firmware);
  });
  rig.expect<ls::Hello>(ls::MessageType::hello);
  rig.send(grant(1, 1000));
  rig.expect<ls::Done>(ls::MessageType::done);
  rig.send(grant(3, 2000));  // #2 skipped
  const auto f = rig.expect<ls::Fault>(ls::MessageType::fault);
  EXPECT_EQ(f.code, ls::FaultCode::out_of_order);
  firmware.join();
  EXPECT_TRUE(faulted);
  EXPECT_NE(text.find("grant #3 (end 2000 us) after #1 (end 1000 us)"), std::string::npos) << text;
}

TEST(HostClock, ShutdownOrAClosedChannelStopsItWithoutAFault) {
  for (const bool close_instead : {false, true}) {
    Pair p;
    bool started = true, running = true, faulted = true;
    std::thread firmware([&] {
      hal::host::HostClock clock(p.firmware, 1.0, 1);
      started = clock.start();
      running = clock.running();
      faulted = clock.faulted();
      ::close(p.firmware);
    });
    {
      RigEnd rig(p.rig);
      rig.expect<ls::Hello>(ls::MessageType::hello);
      if (!close_instead) rig.send_shutdown();
    }  // closes the rig's end
    firmware.join();
    EXPECT_FALSE(started) << (close_instead ? "closed" : "shutdown");
    EXPECT_FALSE(running);
    EXPECT_FALSE(faulted);
  }
}

}  // namespace
