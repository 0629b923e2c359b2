#include "rig/sensor_bus/candump_writer.hpp"

#include <stdexcept>

#include "protocols/candump_log.hpp"

namespace rig::sensor_bus {

CandumpWriter::CandumpWriter(std::ostream& out, std::string iface) : out_(out), iface_(std::move(iface)) {
  if (iface_.empty() || iface_.size() > protocols::kCandumpMaxIfaceBytes ||
      iface_.find(' ') != std::string::npos)
    throw std::invalid_argument("candump log: interface name '" + iface_ +
                                "' must be 1..15 characters without spaces");
}

bool CandumpWriter::write(const protocols::CanFrame& frame, uint64_t time_us) {
  char line[protocols::kCandumpMaxLineBytes];
  const size_t n = protocols::format_candump_line(frame, time_us, iface_.c_str(), line, sizeof line);
  if (n == 0) {
    ++refused_;
    return false;
  }
  out_.write(line, static_cast<std::streamsize>(n));
  out_.put('\n');
  ++lines_;
  return true;
}

}  // namespace rig::sensor_bus
