#pragma once
// One message channel between the rig and a host firmware: the lockstep
// channel or a rig-internal CAN bus (docs/lockstep.md, "Rings").
//
// Always a SOCK_SEQPACKET socket, which tells either end when the other has
// gone (EOF) and which a waiting end can block on. With rings (the rig
// always gives them; --rings-fd), the messages themselves travel through
// two single-producer single-consumer rings in memory both processes map,
// and the socket carries only one-byte doorbells, sent when the receiver
// has said it is about to block: an exchange between two running processes
// costs no system call at all. Without rings every message is one packet.
// Messages keep their order and their bytes either way.
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "hal/host/spin_policy.hpp"

namespace hal::host {

// The shared layout. Atomics on lock-free 64/32-bit words are address-free,
// so they work between processes.
struct Ring {
  static constexpr size_t kBytes = 64 * 1024;  // a power of two
  alignas(64) std::atomic<uint64_t> head{0};   // bytes ever written (producer)
  alignas(64) std::atomic<uint64_t> tail{0};   // bytes ever read (consumer)
  alignas(64) std::atomic<uint32_t> waiting{0};  // the consumer is (about to be) blocked
  alignas(64) uint8_t data[kBytes];
};
struct ChannelRings {
  Ring to_port;  // the rig writes, the firmware reads
  Ring to_rig;
};
// One mapping per firmware process: slot 0 the lockstep channel, slot N CAN
// bus N (1..2). Created by the rig (memfd), inherited by the firmware.
struct RingArea {
  static constexpr uint32_t kMagic = 0x52494E47;  // "RING"
  static constexpr size_t kSlots = 3;
  uint32_t magic = kMagic;
  uint32_t bytes = sizeof(RingArea);
  ChannelRings slot[kSlots];
};

class Channel {
 public:
  // rings == nullptr: plain packets on the socket. rig_side: which ring is
  // this end's to write. The caller keeps the socket and the mapping open.
  Channel(int fd, ChannelRings* rings, bool rig_side);

  int fd() const { return fd_; }
  bool ringed() const { return out_ != nullptr; }

  // False when the message could not be queued (peer gone, or a ring that
  // stayed full for 5 s of wall time); n <= 65535.
  bool send(const uint8_t* data, size_t n);
  // A message: its length (> 0); 0 when the peer closed; -1 on error or, for
  // timeout_ms == 0, when none is waiting; -2 when none came within
  // timeout_ms (< 0: no bound). Spins first when spin says so.
  long recv(uint8_t* out, size_t cap, int timeout_ms, SpinPolicy* spin = nullptr);
  // The next message without taking it (-1: none waiting, 0: peer closed).
  long peek(uint8_t* out, size_t cap);

  // For an end that waits on many channels at once (the rig's poll loop):
  // a message is waiting in the ring (no system call; false without rings).
  bool ring_ready() const;
  // Before blocking in poll() on fd(): arm(), then check ring_ready() again
  // (a message may have come just before), and disarm() after waking. Then
  // drain_doorbells() when poll() saw fd() readable: false when the peer has
  // closed the socket (a message then still in the ring is still readable).
  void arm();
  void disarm();
  bool drain_doorbells();

 private:
  long take(uint8_t* out, size_t cap, bool consume);
  long recv_ringed(uint8_t* out, size_t cap, int timeout_ms, SpinPolicy* spin);

  int fd_;
  Ring* out_ = nullptr;
  Ring* in_ = nullptr;
  bool peer_closed_ = false;
};

}  // namespace hal::host
