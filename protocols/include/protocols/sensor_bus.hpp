#pragma once
// The sensor bus: a firmware's I2C, SPI and GPIO operations tunnelled over CAN
// to the rig's register-level emulators, so the real drivers run unchanged on
// the host. Strictly request/response: the firmware (the master, "node") sends
// one request and waits for its response or times out; the rig's sensor-bus
// server answers every request it can parse.
//
// CAN identifier: 29-bit extended, laid out on byte boundaries so candump's
// 8 hex digits read directly as KK NN TT SS:
//   bits 28..24  KK  kind: 0x01 request (node -> rig), 0x02 response (rig -> node)
//   bits 23..16  NN  node id of the firmware whose transaction it is
//                    (0x01 flight controller, 0x02 LGMD detector)
//   bits 15..8   TT  transaction id (the node's counter, wraps at 256)
//   bits  7..0   SS  segment index: 0 = header frame, 1.. = continuation
// e.g. `01010700` = FC's request #7, header; `02010701` = its response, 2nd frame.
// Requests (kind 0x01) win arbitration over responses (0x02); with one
// transaction in flight per node this only orders frames, never starves one.
//
// Request header (segment 0, dlc 8):
//   [0] op (SensorOp)   [1] bus (SensorBusId)   [2] address: I2C 7-bit address,
//   SPI chip-select index, or GPIO pin (hal::Pin value)
//   [3] tx_len  [4] rx_len  [5..7] tx bytes 0..2
// Response header (segment 0, dlc 8):
//   [0] op  [1] bus  [2] address (echoed)  [3] status (BusReply)
//   [4] rx_len (bytes that follow: the request's rx_len when ack, else 0)
//   [5..7] rx bytes 0..2
// Continuation (segment k >= 1): dlc = min(8, remaining), 8 data bytes each,
//   carrying data bytes 3 + 8(k-1) ...
// Ops: i2c_transfer writes tx then (repeated start) reads rx_len bytes;
// spi_transfer is full duplex, tx_len == rx_len; gpio_write sets pin to tx[0]
// (0/1), tx_len 1, rx_len 0; gpio_read returns the level in rx[0], tx_len 0,
// rx_len 1.
#include <cstddef>
#include <cstdint>

#include "protocols/can_frame.hpp"

namespace protocols {

// Mirrors emulators::bus::Reply value for value (the rig's sensor-bus server
// static_asserts it; protocols includes nothing from emulators).
enum class BusReply : uint8_t {
  ack = 0,           // transaction completed; rx filled
  nack_address = 1,  // no device answered the address (I2C) / nothing on that CS
  nack_data = 2,     // device refused a data byte (I2C)
  stuck = 3,         // device holds the bus / never answers
  bad_request = 4,   // server: unknown bus or op, lengths inconsistent
  // Never on the wire: what the master concludes when no response arrives in
  // its timeout. Kept here so drivers and logs use one vocabulary.
  timeout = 0xFF,
};
constexpr bool is_wire_reply(uint8_t v) { return v <= static_cast<uint8_t>(BusReply::bad_request); }

enum class SensorOp : uint8_t {
  i2c_transfer = 1,
  spi_transfer = 2,
  gpio_write = 3,
  gpio_read = 4,
};

enum class SensorBusId : uint8_t {
  i2c1 = 0x11,
  i2c2 = 0x12,
  i2c3 = 0x13,
  spi1 = 0x21,
  spi2 = 0x22,
  spi3 = 0x23,
  gpio = 0x30,
};

enum class SensorFrameKind : uint8_t { request = 0x01, response = 0x02 };

namespace sensor_node {
constexpr uint8_t flight_controller = 0x01;
constexpr uint8_t detector = 0x02;
}  // namespace sensor_node

// Longest transaction payload in either direction (nRF24L01 W_TX_PAYLOAD is
// 33 bytes, PX4Flow's I2C frame 26, an MPU6050 burst 14; 64 leaves room).
constexpr size_t kSensorMaxDataBytes = 64;
constexpr size_t kSensorHeaderDataBytes = 3;  // data bytes in a header frame
constexpr size_t kSensorSegmentDataBytes = 8;
constexpr size_t sensor_frames_for(size_t data_bytes) {
  return data_bytes <= kSensorHeaderDataBytes
             ? 1
             : 1 + (data_bytes - kSensorHeaderDataBytes + kSensorSegmentDataBytes - 1) /
                       kSensorSegmentDataBytes;
}
constexpr size_t kSensorMaxFrames = sensor_frames_for(kSensorMaxDataBytes);  // 9
static_assert(kSensorMaxFrames == 9);

constexpr uint32_t sensor_can_id(SensorFrameKind kind, uint8_t node, uint8_t txn, uint8_t segment) {
  return (static_cast<uint32_t>(kind) << 24) | (static_cast<uint32_t>(node) << 16) |
         (static_cast<uint32_t>(txn) << 8) | segment;
}
static_assert(sensor_can_id(SensorFrameKind::request, 1, 7, 0) == 0x01010700u);
static_assert(sensor_can_id(SensorFrameKind::response, 0xFF, 0xFF, 0xFF) <= kCanExtIdMask);

// Fields of a sensor-bus CAN id; false when the frame is not a sensor-bus frame
// (standard id, remote frame, or unknown kind).
struct SensorCanId {
  SensorFrameKind kind = SensorFrameKind::request;
  uint8_t node = 0;
  uint8_t txn = 0;
  uint8_t segment = 0;
};
bool parse_sensor_can_id(const CanFrame& f, SensorCanId& out);

struct SensorRequest {
  uint8_t node = 0;
  uint8_t txn = 0;
  SensorOp op = SensorOp::i2c_transfer;
  SensorBusId bus = SensorBusId::i2c1;
  uint8_t address = 0;
  uint8_t tx_len = 0;
  uint8_t rx_len = 0;
  uint8_t tx[kSensorMaxDataBytes] = {};
};

struct SensorResponse {
  uint8_t node = 0;
  uint8_t txn = 0;
  SensorOp op = SensorOp::i2c_transfer;
  SensorBusId bus = SensorBusId::i2c1;
  uint8_t address = 0;
  BusReply status = BusReply::ack;
  uint8_t rx_len = 0;
  uint8_t rx[kSensorMaxDataBytes] = {};
};

// Request checks shared by the encoder and the assembler: op/bus pair
// consistent, lengths within kSensorMaxDataBytes and as the op requires.
bool is_valid(const SensorRequest& r);
bool is_valid(const SensorResponse& r);  // wire status, rx_len 0 unless ack

// Encoders: fill out[0..n) with the frames of one request/response and return
// n, or 0 when max_frames is too small or the message is invalid.
size_t encode_sensor_request(const SensorRequest& r, CanFrame* out, size_t max_frames);
size_t encode_sensor_response(const SensorResponse& r, CanFrame* out, size_t max_frames);

// Everything an assembler rejects, counted per frame.
struct SensorAssemblerStats {
  uint32_t completed = 0;        // whole requests/responses delivered
  uint32_t foreign = 0;          // not a sensor-bus frame, wrong kind, or another node's
  uint32_t bad_header = 0;       // header frame with bad dlc, op, bus, lengths or status
  uint32_t bad_segment = 0;      // continuation with the wrong dlc
  uint32_t duplicate = 0;        // segment seen again (same index as the last one)
  uint32_t out_of_order = 0;     // segment index skipped ahead, or continuation with no header
  uint32_t unexpected_txn = 0;   // response for a transaction not awaited (late, stale)
  uint32_t aborted = 0;          // a new header arrived before the last message completed
};

// The rig's side: assembles requests from one node (the server keeps one
// per node; node_filter 0 accepts any node, one transaction at a time). A
// header identical to the current one, or to the last completed one of the
// same (node, txn), is a duplicate and is not delivered again, so a doubled
// frame never runs a register read twice; a different header with the same
// ids starts over (counted as aborted).
class SensorRequestAssembler {
 public:
  explicit SensorRequestAssembler(uint8_t node_filter = 0) : node_filter_(node_filter) {}
  // True when request() holds a newly completed request.
  bool push(const CanFrame& f);
  // Forget the transaction in progress and the last completed one (the node
  // restarted; its transaction counter starts again).
  void reset();
  const SensorRequest& request() const { return request_; }
  const SensorAssemblerStats& stats() const { return stats_; }
  bool in_progress() const { return in_progress_; }

 private:
  uint8_t node_filter_;
  bool in_progress_ = false;
  bool have_completed_ = false;
  uint8_t completed_node_ = 0;
  uint8_t completed_txn_ = 0;
  uint8_t header_[8] = {};            // data of the current request's header
  uint8_t completed_header_[8] = {};  // data of the last completed request's header
  uint8_t next_segment_ = 0;
  uint8_t received_ = 0;
  SensorRequest request_{};
  SensorAssemblerStats stats_{};
};

// The firmware's side: after sending a request, call expect(request); only
// that transaction's response is delivered, and only if it echoes the
// request's op, bus and address and (when ack) carries its rx_len. Frames of
// other transactions (a late answer to one that timed out) are rejected.
class SensorResponseAssembler {
 public:
  explicit SensorResponseAssembler(uint8_t node) : node_(node) {}
  void expect(const SensorRequest& sent);
  // Stop waiting (the master timed out): later frames of it are unexpected.
  void cancel() { waiting_ = false; in_progress_ = false; }
  // True when response() holds the awaited response, complete.
  bool push(const CanFrame& f);
  const SensorResponse& response() const { return response_; }
  const SensorAssemblerStats& stats() const { return stats_; }
  bool waiting() const { return waiting_; }

 private:
  uint8_t node_;
  bool waiting_ = false;
  bool in_progress_ = false;
  bool have_completed_ = false;
  uint8_t completed_txn_ = 0;
  uint8_t header_[8] = {};  // data of the response header being assembled
  SensorRequest expected_{};
  uint8_t next_segment_ = 0;
  uint8_t received_ = 0;
  SensorResponse response_{};
  SensorAssemblerStats stats_{};
};

// Motor report (node -> rig, not a transaction: nothing answers it). A node
// whose ESC outputs the rig cannot see on pins (a board on a real bus) puts
// the pulse widths it commands on the sensor bus. Id `03 NN QQ 00`: kind
// 0x03, node, a sequence counter that wraps at 256, segment 0; it loses
// arbitration to every request and response. dlc 8: pulse_us[0..3] u16
// little-endian, in microseconds (0: the channel is not driven).
constexpr uint8_t kMotorReportKind = 0x03;
constexpr size_t kMotorReportChannels = 4;
struct MotorReport {
  uint8_t node = 0;
  uint8_t sequence = 0;
  uint16_t pulse_us[kMotorReportChannels] = {};
};
CanFrame encode_motor_report(const MotorReport& r);
// False when the frame is not a motor report (standard id, remote, another
// kind, segment not 0, dlc not 8).
bool decode_motor_report(const CanFrame& f, MotorReport& out);

}  // namespace protocols
