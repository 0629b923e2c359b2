#pragma once
// Result of every HAL operation. Firmware returns and counts these; nothing
// in the HAL throws (the board build has no exceptions).
#include <cstdint>

namespace hal {

enum class Status : uint8_t {
  ok = 0,
  timeout,     // the peer did not answer within the stated time
  nack,        // I2C address or data byte not acknowledged
  busy,        // resource in use (try again later)
  overrun,     // data was lost because a buffer was full
  closed,      // the link's other end has gone (PTY hang-up, bus down)
  bad_arg,     // caller error: length, channel or address out of range
  error,       // anything else the hardware reports (bus error, arbitration)
};

constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::timeout: return "timeout";
    case Status::nack: return "nack";
    case Status::busy: return "busy";
    case Status::overrun: return "overrun";
    case Status::closed: return "closed";
    case Status::bad_arg: return "bad_arg";
    case Status::error: return "error";
  }
  return "?";
}

}  // namespace hal
