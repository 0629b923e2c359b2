#pragma once
// A hal::Uart for tests: the test queues bytes that become readable at a
// given simulated time (as if they had arrived over the line), and every byte
// the firmware writes is kept. TX behaves like the host port's: a FIFO of
// tx_fifo_bytes that drains one byte per 10 bit-times of simulated time, so
// write() takes no more than tx_free(). RX timing is the test's business: it
// chooses the arrival times.
#include <cstdint>
#include <deque>
#include <vector>

#include "hal/uart.hpp"
#include "test_support/sim_clock.hpp"

namespace test_support {

class FakeUart final : public hal::Uart {
 public:
  FakeUart(const SimClock& clock, uint32_t baud, size_t rx_capacity = 256, size_t tx_fifo_bytes = 64)
      : clock_(clock), baud_(baud), rx_capacity_(rx_capacity), tx_fifo_bytes_(tx_fifo_bytes) {}

  // Bytes become readable once the clock reaches at_us.
  void inject(const uint8_t* data, size_t n, hal::TimeUs at_us);
  void inject(const std::vector<uint8_t>& bytes, hal::TimeUs at_us) { inject(bytes.data(), bytes.size(), at_us); }
  const std::vector<uint8_t>& written() const { return tx_; }
  void set_state(hal::Status s) { state_ = s; }

  size_t write(const uint8_t* data, size_t n) override;
  size_t read(uint8_t* data, size_t n) override;
  size_t tx_free() const override;
  uint32_t baud() const override { return baud_; }
  hal::Status state() const override { return state_; }
  hal::UartStats stats() const override { return stats_; }

 private:
  struct Pending { uint8_t byte; hal::TimeUs at_us; };
  const SimClock& clock_;
  uint32_t baud_;
  size_t rx_capacity_;
  size_t tx_fifo_bytes_;
  hal::TimeUs tx_idle_at_us_ = 0;  // when the last queued byte has left
  std::deque<Pending> pending_;  // in arrival order
  std::vector<uint8_t> tx_;
  hal::Status state_ = hal::Status::ok;
  hal::UartStats stats_{};
};

}  // namespace test_support
