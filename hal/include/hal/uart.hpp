#pragma once
// A USART as firmware sees it: non-blocking, byte-oriented, with the line's
// baud honoured by the port (on the host, in simulated time: a byte written
// now leaves the TX FIFO 10 bit-times later, so write() accepts no more than
// the FIFO holds).
#include <cstddef>
#include <cstdint>

#include "hal/status.hpp"

namespace hal {

struct UartStats {
  uint32_t rx_bytes = 0;
  uint32_t tx_bytes = 0;
  uint32_t rx_overruns = 0;   // bytes lost because the RX buffer was full
  uint32_t framing_errors = 0;
};

class Uart {
 public:
  virtual ~Uart() = default;
  // Queues up to n bytes; returns how many were accepted (0 when full).
  virtual size_t write(const uint8_t* data, size_t n) = 0;
  // Copies up to n received bytes; returns how many (0 when none).
  virtual size_t read(uint8_t* data, size_t n) = 0;
  virtual size_t tx_free() const = 0;
  virtual uint32_t baud() const = 0;
  // closed when the other end hung up (host) or the port is not configured.
  virtual Status state() const = 0;
  virtual UartStats stats() const = 0;
};

}  // namespace hal
