// The rig-internal bus (hal::host::open_fd_can): packets of frames with a
// kind and a time go across a socketpair whole, frame by frame receive()
// still works, and anything malformed or missing is reported, not hung on.
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>

#include "hal/host/can_link.hpp"
#include "protocols/lockstep.hpp"

using hal::host::BusPacket;
using hal::host::CanLink;
using hal::host::LinkRecv;

namespace {

struct Pair {
  int raw[2] = {-1, -1};
  std::unique_ptr<CanLink> a, b;
  Pair() {
    EXPECT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, raw), 0);
    std::string error;
    a = hal::host::open_fd_can(raw[0], error, true);
    b = hal::host::open_fd_can(raw[1], error, true);
    EXPECT_TRUE(a && b) << error;
  }
};

protocols::CanFrame frame(uint32_t id, uint8_t dlc, uint8_t fill) {
  protocols::CanFrame f;
  f.id = id;
  f.extended = true;
  f.dlc = dlc;
  for (uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<uint8_t>(fill + i);
  return f;
}

void expect_same(const protocols::CanFrame& x, const protocols::CanFrame& y) {
  EXPECT_EQ(x.id, y.id);
  EXPECT_EQ(x.extended, y.extended);
  EXPECT_EQ(x.dlc, y.dlc);
  EXPECT_EQ(std::memcmp(x.data, y.data, x.dlc), 0);
}

}  // namespace

TEST(FdCanLink, PacketCarriesKindTimeAndFrames) {
  Pair p;
  ASSERT_TRUE(p.a->carries_packets());
  BusPacket out;
  out.kind = BusPacket::Kind::request;
  out.time_us = 0x0123456789ABull;
  out.count = 3;
  for (uint8_t i = 0; i < 3; ++i) out.frames[i] = frame(0x1000 + i, static_cast<uint8_t>(6 + i), i);
  ASSERT_TRUE(p.a->send_packet(out));
  BusPacket in;
  ASSERT_EQ(p.b->receive_packet(in, 1000), LinkRecv::frame);
  EXPECT_EQ(in.kind, BusPacket::Kind::request);
  EXPECT_EQ(in.time_us, out.time_us);
  ASSERT_EQ(in.count, 3);
  for (int i = 0; i < 3; ++i) expect_same(in.frames[i], out.frames[i]);
}

TEST(FdCanLink, ResponseWithoutFramesSaysNever) {
  Pair p;
  BusPacket out;
  out.kind = BusPacket::Kind::response;
  out.time_us = protocols::lockstep::kBusReplyNever;
  ASSERT_TRUE(p.b->send_packet(out));
  BusPacket in;
  ASSERT_EQ(p.a->receive_packet(in, 1000), LinkRecv::frame);
  EXPECT_EQ(in.kind, BusPacket::Kind::response);
  EXPECT_EQ(in.count, 0);
  EXPECT_EQ(in.time_us, protocols::lockstep::kBusReplyNever);
}

TEST(FdCanLink, FramesOfAPacketComeOutOneByOne) {
  Pair p;
  BusPacket out;
  out.count = 2;
  out.frames[0] = frame(0x10, 8, 0x40);
  out.frames[1] = frame(0x11, 2, 0x50);
  ASSERT_TRUE(p.a->send_packet(out));
  ASSERT_TRUE(p.a->send(frame(0x12, 1, 0x60)));
  protocols::CanFrame f;
  ASSERT_EQ(p.b->receive(f, 1000), LinkRecv::frame);
  expect_same(f, out.frames[0]);
  // What receive() left of that packet comes first, as a plain packet.
  BusPacket rest;
  ASSERT_EQ(p.b->receive_packet(rest, 1000), LinkRecv::frame);
  EXPECT_EQ(rest.kind, BusPacket::Kind::frames);
  ASSERT_EQ(rest.count, 1);
  expect_same(rest.frames[0], out.frames[1]);
  ASSERT_EQ(p.b->receive(f, 0), LinkRecv::frame);
  expect_same(f, frame(0x12, 1, 0x60));
  EXPECT_EQ(p.b->receive(f, 0), LinkRecv::timeout);
}

TEST(FdCanLink, MalformedPacketsAreRejected) {
  Pair p;
  uint8_t bad[32] = {};
  bad[0] = 7;  // no such kind
  ASSERT_EQ(send(p.raw[0], bad, 16, 0), 16);
  bad[0] = 0;
  bad[1] = 2;  // says two records, carries one
  ASSERT_EQ(send(p.raw[0], bad, 32, 0), 32);
  bad[1] = 1;
  bad[3] = 1;  // a reserved header byte set
  ASSERT_EQ(send(p.raw[0], bad, 32, 0), 32);
  BusPacket in;
  EXPECT_EQ(p.b->receive_packet(in, 1000), LinkRecv::rejected);
  EXPECT_EQ(p.b->receive_packet(in, 1000), LinkRecv::rejected);
  EXPECT_EQ(p.b->receive_packet(in, 1000), LinkRecv::rejected);
  EXPECT_EQ(p.b->receive_packet(in, 0), LinkRecv::timeout);
}

TEST(FdCanLink, WaitIsBoundedAndAClosedPeerIsSeen) {
  Pair p;
  BusPacket in;
  EXPECT_EQ(p.b->receive_packet(in, 20), LinkRecv::timeout);  // bounded wall wait
  p.a.reset();  // closes its end
  EXPECT_EQ(p.b->receive_packet(in, 1000), LinkRecv::closed);
}

TEST(FdCanLink, TooManyFramesAreNotSent) {
  Pair p;
  BusPacket out;
  out.count = BusPacket::kMaxFrames + 1;
  EXPECT_FALSE(p.a->send_packet(out));
}
