#pragma once
// hal::Uart on a USART, interrupt driven: the handler moves bytes between
// the data register and two rings, so write() and read() never wait.
// write() also fills the data register itself when it is empty, which saves
// one interrupt per burst.
#include <cstddef>
#include <cstdint>

#include "hal/status.hpp"
#include "hal/stm32f4/regs/irq.hpp"
#include "hal/stm32f4/spsc_ring.hpp"
#include "hal/uart.hpp"

namespace hal::stm32f4 {

class Usart final : public hal::Uart {
 public:
  static constexpr size_t kRxBytes = 256;  // 22 ms at 115200 baud between reads
  static constexpr size_t kTxBytes = 256;  // a whole detector frame burst

  Usart(uintptr_t base, Irq irq) : base_(base), irq_(irq) {}
  // The caller has enabled the peripheral clock and set up the pins.
  hal::Status init(uint32_t pclk_hz, uint32_t baud, uint8_t irq_priority);
  void on_irq();  // from the USARTn handler

  size_t write(const uint8_t* data, size_t n) override;
  size_t read(uint8_t* data, size_t n) override;
  size_t tx_free() const override { return tx_.free(); }
  uint32_t baud() const override { return baud_; }
  hal::Status state() const override { return ready_ ? hal::Status::ok : hal::Status::closed; }
  hal::UartStats stats() const override;

  // Bytes queued but not yet in the data register.
  size_t tx_pending() const { return tx_.size(); }

 private:
  // Interrupts masked by the caller.
  void move_to_data_register();

  uintptr_t base_;
  Irq irq_;
  bool ready_ = false;
  uint32_t baud_ = 0;
  SpscRing<uint8_t, kRxBytes> rx_;
  SpscRing<uint8_t, kTxBytes> tx_;
  // Written by the handler only.
  volatile uint32_t rx_bytes_ = 0, tx_bytes_ = 0, rx_overruns_ = 0, framing_errors_ = 0,
                    noise_errors_ = 0, parity_errors_ = 0;
};

}  // namespace hal::stm32f4
