#pragma once
// hal::CanBus on bxCAN1: one filter bank accepts every identifier into FIFO 0,
// whose interrupt moves frames into a ring; send() takes the first empty
// transmit mailbox and never waits. Bus-off recovers automatically (ABOM).
#include <cstdint>

#include "hal/can.hpp"
#include "hal/stm32f4/spsc_ring.hpp"

namespace hal::stm32f4 {

class BxCan final : public hal::CanBus {
 public:
  static constexpr size_t kRxFrames = 32;  // 0.5 ms of a saturated 1 Mbit/s bus is ~8

  explicit BxCan(uintptr_t base) : base_(base) {}
  // The caller has enabled the peripheral clock and the pins.
  hal::Status init(uint32_t pclk1_hz, uint32_t bitrate, uint8_t irq_priority);
  void on_rx0_irq();
  void on_sce_irq();

  hal::Status send(const hal::CanFrame& frame) override;
  bool receive(hal::CanFrame& out) override;
  hal::CanStats stats() const override;

 private:
  bool wait_msr(uint32_t mask, bool set, uint32_t polls);

  uintptr_t base_;
  bool ready_ = false;
  SpscRing<hal::CanFrame, kRxFrames> rx_;
  uint32_t tx_frames_ = 0;
  volatile uint32_t rx_frames_ = 0, rx_overruns_ = 0, bus_errors_ = 0;
};

}  // namespace hal::stm32f4
