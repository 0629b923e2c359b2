#pragma once
// System calls on an inherited SOCK_SEQPACKET socket (the lockstep channel,
// the rig-internal CAN bus): one message per packet.
#include <cstddef>
#include <cstdint>

namespace hal::host {

// True when the whole packet was sent.
bool send_packet(int fd, const uint8_t* data, size_t n);
// Packet length (> 0), 0 when the peer closed, -1 on error, -2 on timeout.
// timeout_ms < 0 waits forever.
long recv_packet(int fd, uint8_t* out, size_t cap, int timeout_ms);
// True when fd is an open socket of type SOCK_SEQPACKET.
bool is_seqpacket_socket(int fd);

}  // namespace hal::host
