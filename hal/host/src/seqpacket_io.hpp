#pragma once
// System calls on an inherited SOCK_SEQPACKET socket (the lockstep channel,
// the rig-internal CAN bus): one message per packet.
#include <cstddef>
#include <cstdint>

#include "hal/host/spin_policy.hpp"

namespace hal::host {

// True when the whole packet was sent.
bool send_packet(int fd, const uint8_t* data, size_t n);
// Packet length (> 0), 0 when the peer closed, -1 on error, -2 on timeout.
// timeout_ms < 0 waits forever.
long recv_packet(int fd, uint8_t* out, size_t cap, int timeout_ms, SpinPolicy* spin = nullptr);
// Polls with non-blocking recv() for up to spin_ns of wall time: the packet
// length, 0 when the peer closed, -1 on error, -2 when nothing came. For a
// reply expected within microseconds: a blocking wait would let this core
// go idle, and waking an idle (virtual) CPU costs far more than the spin.
long spin_recv_packet(int fd, uint8_t* out, size_t cap, uint64_t spin_ns);
// The next packet's bytes without taking it: length, 0 when the peer
// closed, -1 when none is waiting.
long peek_packet(int fd, uint8_t* out, size_t cap);
// Waits until a or b (either may be -1) is readable or closed, at most
// timeout_ms; returns bit 0 for a, bit 1 for b (0: timeout).
int wait_readable(int a, int b, int timeout_ms);
// True when fd is an open socket of type SOCK_SEQPACKET.
bool is_seqpacket_socket(int fd);

}  // namespace hal::host
