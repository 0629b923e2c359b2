#pragma once
// The rig's lockstep messages: how the rig grants simulated time to a host
// firmware process and how the process reports back (docs/lockstep.md has
// the sequence). One message per SOCK_SEQPACKET packet, little-endian,
// byte-explicit: every field is written and read one byte at a time by
// lockstep.cpp, never by memcpy of a struct.
//
// Packet = 4-byte header + body:
//   [0]   type          (MessageType)
//   [1]   version       (kLockstepVersion)
//   [2:4] body_bytes    (u16, must equal the packet length - 4)
//
// Times are microseconds of simulated time since firmware start (TimeUs).
// Every time-stamped event in a message marks the instant the event is
// complete: a UART byte at the end of its stop bit, a camera frame at its
// VSYNC, a pin at its edge.
#include <cstddef>
#include <cstdint>

namespace protocols::lockstep {

using TimeUs = uint64_t;

constexpr uint8_t kLockstepVersion = 1;
constexpr size_t kHeaderBytes = 4;
// Largest packet either side sends; a receive buffer of this size always fits.
constexpr size_t kMaxPacketBytes = 8192;

constexpr uint8_t kMaxUsarts = 6;    // USART1..6
constexpr uint8_t kMaxCanBuses = 2;  // CAN1..2
constexpr size_t kMaxByteRuns = 255;    // per Grant (rx) and per Done (tx); u8 count
constexpr size_t kMaxFrameEvents = 4;   // camera frames completing in one quantum
constexpr size_t kMaxPinEvents = 64;    // GPIO edges per Grant / Done
constexpr size_t kMaxPwmEvents = 128;   // PWM pulse changes per Done
constexpr size_t kMaxFaultText = 160;   // bytes of text in a Fault

enum class MessageType : uint8_t {
  hello = 1,     // port -> rig, once, before anything else
  grant = 2,     // rig -> port: run up to end_us
  done = 3,      // port -> rig: reached the grant's end; what it output
  shutdown = 4,  // rig -> port: stop (Board::running() becomes false)
  fault = 5,     // port -> rig: the port cannot go on (then it exits)
  bus_time = 6,  // port -> rig: sent just before each sensor-bus request
  bus_reply = 7, // rig -> port: when the reply to that request is due (or never)
};

// A run of bytes on one USART, complete back to back: byte i is complete at
// first_us + (i * spacing_ns) / 1000 (integer division). A link at B baud
// with 10 bits per byte has spacing_ns = 10e9 / B. A lone byte is a run of 1.
// Encoded in 16 bytes: usart u8, line_flags u8, count u16, spacing_ns u32,
// first_us u64.
//
// line_flags are the receiver's line-status flags for every byte of the run,
// as the STM32 USART's SR would show them on reading that byte (RM0090
// 30.6.1); the rig sends a flagged byte as a run of its own. Only Grant rx
// runs carry them: a Done tx run's line_flags must be 0.
constexpr uint8_t kLineFramingError = 0x01;  // FE: the stop bit was sampled low
constexpr uint8_t kLineNoise = 0x02;         // NF: the samples of a bit disagreed
constexpr uint8_t kLineParityError = 0x04;   // PE: the parity bit did not match
constexpr uint8_t kLineFlagsMask = kLineFramingError | kLineNoise | kLineParityError;

struct ByteRun {
  uint8_t usart = 0;   // 1..6
  uint16_t count = 0;  // >= 1
  uint32_t spacing_ns = 0;
  TimeUs first_us = 0;
  uint8_t line_flags = 0;  // kLine* bits; last so that {usart, count, spacing, first} still reads as before
};
constexpr size_t kByteRunBytes = 16;

constexpr TimeUs byte_time_us(const ByteRun& run, uint32_t index) {
  return run.first_us + (static_cast<uint64_t>(index) * run.spacing_ns) / 1000u;
}

// A camera frame the rig wrote into shared-memory slot `slot`
// (protocols/camera_shm.hpp) before granting. Encoded in 16 bytes:
// sequence u32, slot u8, reserved u8[3] (0), captured_us u64.
struct FrameEvent {
  uint32_t sequence = 0;
  uint8_t slot = 0;
  TimeUs captured_us = 0;
};
constexpr size_t kFrameEventBytes = 16;

// A GPIO edge (hal::Pin numbering). Encoded in 12 bytes: pin u8, level u8
// (0/1), reserved u16 (0), time_us u64.
struct PinEvent {
  uint8_t pin = 0;
  bool high = false;
  TimeUs time_us = 0;
};
constexpr size_t kPinEventBytes = 12;

// A PWM pulse-width change. Encoded in 12 bytes: channel u8, reserved u8 (0),
// pulse_us u16, time_us u64.
struct PwmEvent {
  uint8_t channel = 0;
  uint16_t pulse_us = 0;
  TimeUs time_us = 0;
};
constexpr size_t kPwmEventBytes = 12;

// Hello, body 8 bytes: node_id u16, reserved u16 (0), pid u32.
struct Hello {
  uint16_t node_id = 0;
  uint32_t pid = 0;
};
constexpr size_t kHelloBodyBytes = 8;

// Grant, body 24 bytes fixed + entries:
//   sequence u32, reserved u32 (0), end_us u64,
//   n_rx_runs u8, n_frames u8, n_pin_events u8, reserved u8 (0),
//   can_rx_due[2] u16 each,
//   then n_rx_runs ByteRun, n_frames FrameEvent, n_pin_events PinEvent.
// The rig has written every byte of every rx run to the USART's PTY master,
// every camera frame into its slot, and can_rx_due[k] records (or frames)
// onto CAN(k+1), before it sends the Grant. Sequences start at 1 and go up
// by one; end_us never goes down.
struct Grant {
  uint32_t sequence = 0;
  TimeUs end_us = 0;
  uint8_t n_rx_runs = 0;
  ByteRun rx_runs[kMaxByteRuns] = {};
  uint8_t n_frames = 0;
  FrameEvent frames[kMaxFrameEvents] = {};
  uint8_t n_pin_events = 0;
  PinEvent pin_events[kMaxPinEvents] = {};  // inputs driven by the rig
  uint16_t can_rx_due[kMaxCanBuses] = {};
};
constexpr size_t kGrantFixedBytes = 24;

// Done flags (bit set = condition).
constexpr uint8_t kDoneTxOverflow = 0x01;   // more tx runs than kMaxByteRuns
constexpr uint8_t kDonePinOverflow = 0x02;  // more pin edges than kMaxPinEvents
constexpr uint8_t kDonePwmOverflow = 0x04;  // more PWM changes than kMaxPwmEvents
constexpr uint8_t kDoneStopping = 0x08;     // firmware returned from firmware_main

// Done, body 24 bytes fixed + entries:
//   sequence u32 (the grant's), flags u8, n_tx_runs u8, n_pin_events u8,
//   reserved u8 (0), now_us u64, can_tx[2] u16 each, n_pwm_events u32,
//   then n_tx_runs ByteRun, n_pin_events PinEvent, n_pwm_events PwmEvent.
// now_us is the firmware's clock: the grant's end_us, or later when a
// blocking transaction ran past it. The port has written every byte of every
// tx run to the USART's PTY slave and can_tx[k] frames onto CAN(k+1) before
// it sends Done. Events are in time order per kind.
struct Done {
  uint32_t sequence = 0;
  uint8_t flags = 0;
  TimeUs now_us = 0;
  uint8_t n_tx_runs = 0;
  ByteRun tx_runs[kMaxByteRuns] = {};
  uint8_t n_pin_events = 0;
  PinEvent pin_events[kMaxPinEvents] = {};  // outputs driven by the firmware
  uint16_t n_pwm_events = 0;
  PwmEvent pwm_events[kMaxPwmEvents] = {};
  uint16_t can_tx[kMaxCanBuses] = {};
};
constexpr size_t kDoneFixedBytes = 24;

static_assert(kHeaderBytes + kGrantFixedBytes + kMaxByteRuns * kByteRunBytes +
                  kMaxFrameEvents * kFrameEventBytes + kMaxPinEvents * kPinEventBytes <=
              kMaxPacketBytes);
static_assert(kHeaderBytes + kDoneFixedBytes + kMaxByteRuns * kByteRunBytes +
                  kMaxPinEvents * kPinEventBytes + kMaxPwmEvents * kPwmEventBytes <=
              kMaxPacketBytes);
static_assert(kMaxByteRuns <= 255 && kMaxFrameEvents <= 255 && kMaxPinEvents <= 255);

// Shutdown, empty body.

// BusTime, body 8 bytes: now_us u64. The port sends it on the lockstep socket
// immediately before the frames of each sensor-bus request, so the rig's
// sensor-bus server hands the emulators the simulated time at which the
// transaction starts (the CAN frames of protocols/sensor_bus.hpp carry none).
struct BusTime {
  TimeUs now_us = 0;
};
constexpr size_t kBusTimeBodyBytes = 8;

// BusReply, body 8 bytes: due_us u64. The rig sends it on the lockstep socket
// before the response frames of a request whose reply is late (an injected
// bus or device delay): the port's master sees the reply complete at due_us,
// or times out if that is past its timeout. due_us = kBusReplyNever: no reply
// will come (a silent device); the master times out at once in simulated
// time instead of waiting out its wall bound. Without a BusReply the reply
// is complete when the transaction's bus time has passed.
struct BusReplyDue {
  TimeUs due_us = 0;
};
constexpr TimeUs kBusReplyNever = ~TimeUs{0};
constexpr size_t kBusReplyBodyBytes = 8;

// Fault, body: code u16, text_bytes u16, text (not NUL-terminated).
enum class FaultCode : uint16_t {
  protocol = 1,       // a message from the rig did not decode
  rx_timeout = 2,     // bytes or frames the grant named did not arrive in time
  io = 3,             // a PTY, bus or shared-memory operation failed
  out_of_order = 4,   // grant sequence or time went backwards
};
struct Fault {
  FaultCode code = FaultCode::protocol;
  uint16_t text_bytes = 0;
  char text[kMaxFaultText] = {};
};

// Why a packet did not decode, and the byte offset of the offending field.
enum class DecodeError : uint8_t {
  none = 0,
  truncated,        // packet shorter than its header or its counts imply
  bad_version,
  bad_type,         // not the type the caller asked for
  bad_length,       // body_bytes disagrees with the packet length
  too_many,         // a count above its kMax
  bad_field,        // a value out of range (usart 0 or > 6, count 0, level > 1, ...)
  reserved_nonzero, // a reserved byte is not zero
};
struct DecodeResult {
  DecodeError error = DecodeError::none;
  size_t offset = 0;  // byte offset in the packet where the error was found
  constexpr bool ok() const { return error == DecodeError::none; }
};
const char* to_string(DecodeError e);

// The type byte of a packet, or false if it is shorter than a header.
bool peek_type(const uint8_t* packet, size_t n, MessageType& out);

// Encoders return the packet length, or 0 if `cap` is too small, a count
// exceeds its kMax, or a run has line_flags its message may not carry.
size_t encode(const Hello& m, uint8_t* out, size_t cap);
size_t encode(const Grant& m, uint8_t* out, size_t cap);
size_t encode(const Done& m, uint8_t* out, size_t cap);
size_t encode_shutdown(uint8_t* out, size_t cap);
size_t encode(const Fault& m, uint8_t* out, size_t cap);
size_t encode(const BusTime& m, uint8_t* out, size_t cap);
size_t encode(const BusReplyDue& m, uint8_t* out, size_t cap);

DecodeResult decode(const uint8_t* packet, size_t n, Hello& out);
DecodeResult decode(const uint8_t* packet, size_t n, Grant& out);
DecodeResult decode(const uint8_t* packet, size_t n, Done& out);
DecodeResult decode_shutdown(const uint8_t* packet, size_t n);
DecodeResult decode(const uint8_t* packet, size_t n, Fault& out);
DecodeResult decode(const uint8_t* packet, size_t n, BusTime& out);
DecodeResult decode(const uint8_t* packet, size_t n, BusReplyDue& out);

// Builds a Fault from text (truncated to kMaxFaultText).
Fault make_fault(FaultCode code, const char* text);

}  // namespace protocols::lockstep
