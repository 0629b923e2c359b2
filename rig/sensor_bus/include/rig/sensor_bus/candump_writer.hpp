#pragma once
// The sensor bus's traffic as a `candump -L` log (protocols/candump_log.hpp
// formats each line): `(SECONDS.MICROS) IFACE ID#DATA`, one frame per line,
// timestamps in simulated time, so `canplayer -I FILE` replays it (with
// vcan0=IFACE to move it to another interface).
#include <cstdint>
#include <ostream>
#include <string>

#include "protocols/can_frame.hpp"

namespace rig::sensor_bus {

class CandumpWriter {
 public:
  // iface: 1..15 characters, no space (throws std::invalid_argument otherwise).
  CandumpWriter(std::ostream& out, std::string iface);

  // False (and counted) when the frame cannot be a CAN frame (dlc > 8, id
  // out of range): nothing is written for it.
  bool write(const protocols::CanFrame& frame, uint64_t time_us);
  uint64_t lines_written() const { return lines_; }
  uint64_t frames_refused() const { return refused_; }
  const std::string& iface() const { return iface_; }

 private:
  std::ostream& out_;
  std::string iface_;
  uint64_t lines_ = 0;
  uint64_t refused_ = 0;
};

}  // namespace rig::sensor_bus
