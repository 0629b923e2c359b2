#pragma once
// Decodes what a serial device says, as one record per frame (or per line
// of console text), and counts good and bad frames. No I/O: monitor feeds it
// from a device, probe feeds one per candidate kind at each baud.
//
//   detector   the detector link (protocols/detector_link.hpp): LgmdResult
//              and Heartbeat frames, sync A5 5A
//   telemetry  the FC's telemetry frames (protocols/telemetry.hpp), one per
//              nRF24L01 packet; a receiver that dumps its 32-byte packets to
//              a UART passes the radio's padding too, which the streaming
//              decoder skips as garbage bytes, not bad frames
//   console    text lines (the FC's USART3 console); a line holding bytes
//              that are not printable ASCII (tab and CR allowed) is bad,
//              as are lines over kMaxConsoleLine characters
//
// Bad frames are candidate frames the decoder rejected (bad length,
// version, unknown id, CRC, truncated) plus frames with a field out of
// range; garbage bytes (noise between frames) are counted apart.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "protocols/detector_link.hpp"
#include "protocols/telemetry.hpp"

namespace rig::bringup {

enum class StreamKind : uint8_t { detector, telemetry, console };
const char* to_string(StreamKind k);
std::optional<StreamKind> parse_stream_kind(std::string_view name);

// One decoded frame: its message name and its fields in a fixed order.
struct Record {
  double t_s = 0.0;
  std::string message;  // result, heartbeat, attitude, ..., line, bad-line
  std::vector<std::pair<std::string, std::string>> fields;
  std::optional<protocols::TelemetryMessage> telemetry;  // a telemetry record: the message itself
};
// "12.345678 result seq=3 U=1.50 ...": the live one-line form.
std::string format_line(const Record& r);

struct StreamCounts {
  uint64_t bytes = 0;
  uint64_t good = 0;
  uint64_t bad = 0;
  uint64_t garbage_bytes = 0;
  uint64_t hang_ups = 0;  // set by the command, not the decoder
};

class StreamMonitor {
 public:
  static constexpr size_t kMaxConsoleLine = 240;

  explicit StreamMonitor(StreamKind kind);
  StreamKind kind() const { return kind_; }

  // Bytes in (arrived at t_s); every record they completed is appended to out.
  void feed(const uint8_t* data, size_t n, double t_s, std::vector<Record>& out);
  // End of stream or hang-up: a partial frame counts as bad (truncated), a
  // partial console line is emitted.
  void finish(double t_s, std::vector<Record>& out);
  StreamCounts counts() const;

  // The CSV columns of this kind: t_s, message, then every field any of its
  // messages has (empty where a message lacks one).
  std::vector<std::string> csv_columns() const;
  std::string csv_header() const;
  std::string csv_row(const Record& r) const;

 private:
  void take_detector(protocols::DetectorLinkDecoder::Event e, double t_s, std::vector<Record>& out);
  void take_telemetry(double t_s, std::vector<Record>& out);
  void end_console_line(double t_s, std::vector<Record>& out);

  StreamKind kind_;
  protocols::DetectorLinkDecoder detector_;
  protocols::TelemetryDecoder telemetry_;
  std::string line_;
  bool line_bad_ = false;
  uint64_t bytes_ = 0;
  uint64_t console_good_ = 0;
  uint64_t console_bad_ = 0;
};

}  // namespace rig::bringup
