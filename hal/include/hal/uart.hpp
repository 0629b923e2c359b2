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
  // Bytes received with a line-status error flag (RM0090 30.6.1). A byte with
  // a framing or parity error is discarded (its value is not what was sent
  // and the frame decoder's CRC would reject it anyway); a byte with only the
  // noise flag is delivered, as its sampled value is the majority's.
  uint32_t framing_errors = 0;  // FE: stop bit sampled low
  uint32_t noise_errors = 0;    // NF: the samples of a bit disagreed
  uint32_t parity_errors = 0;   // PE: parity bit wrong (only with parity framing)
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
