#pragma once
// A USART on a PTY (or tty), with the line's baud honoured in simulated time.
//
// RX: in lockstep the bytes a Grant names are read from the PTY before the
// quantum starts and each becomes readable at its own completion time
// (protocols::lockstep::byte_time_us); the RX ring holds kRxRingBytes, and a
// byte completing while it is full is lost (counted in rx_overruns), as on
// the board's DMA ring. A run's line_flags are the SR flags the STM32 would
// show with each of its bytes, handled as hal/stm32f4's interrupt handler
// does: framing and parity errors are counted and the byte discarded, noise
// is counted and the byte kept; a discarded byte takes no room in the ring.
// The flags are counted when the byte becomes readable, at the next read().
// TX: write() queues into a kTxFifoBytes FIFO that drains one byte per 10
// bit-times, back to back while it is not empty. At a quantum's end the bytes
// finished by then go to the PTY and are listed in Done as runs.
#include <cstdint>
#include <deque>
#include <string>

#include "hal/clock.hpp"
#include "hal/uart.hpp"
#include "quantum_participant.hpp"

namespace hal::host {

class PtyUart final : public hal::Uart, public QuantumParticipant {
 public:
  static constexpr size_t kRxRingBytes = 256;
  static constexpr size_t kTxFifoBytes = 64;

  // fd: an open raw tty (owned; closed on destruction).
  PtyUart(uint8_t usart, int fd, uint32_t baud, const hal::Clock& clock, bool lockstep,
          uint32_t rx_timeout_ms);
  ~PtyUart() override;
  PtyUart(const PtyUart&) = delete;
  PtyUart& operator=(const PtyUart&) = delete;

  size_t write(const uint8_t* data, size_t n) override;
  size_t read(uint8_t* data, size_t n) override;
  size_t tx_free() const override;
  uint32_t baud() const override { return baud_; }
  Status state() const override;
  UartStats stats() const override { return stats_; }

  bool on_grant(const protocols::lockstep::Grant& grant, std::string& error) override;
  void on_flush(TimeUs now_us, protocols::lockstep::Done* done) override;
  void on_poll(TimeUs now_us) override;

 private:
  struct RxByte {
    TimeUs time_us;
    uint8_t value;
    uint8_t line_flags;  // protocols::lockstep::kLine*
  };
  size_t settle_flags(size_t visible);
  struct TxByte {
    TimeUs time_us;   // end of its stop bit
    uint8_t value;
    bool run_start;   // first byte of a back-to-back run
  };
  size_t unsent(TimeUs now_us) const;
  void rebase_front_run();

  uint8_t usart_;
  int fd_;
  uint32_t baud_;
  uint32_t byte_ns_;
  const hal::Clock& clock_;
  bool lockstep_;
  uint32_t rx_timeout_ms_;
  mutable bool hung_up_ = false;
  std::deque<RxByte> rx_;
  std::deque<TxByte> tx_;
  TimeUs run_first_us_ = 0;   // the current TX run: byte i at first + i*byte_ns/1000
  uint32_t run_index_ = 0;    // index of the last byte queued in the current run
  UartStats stats_{};
};

}  // namespace hal::host
