#pragma once
// hal::Board for the STM32F407VG. The port's main() (entry/main.cpp) builds
// one, calls bring_up() (clocks, FPU already on, SysTick, DWT, GPIO) and then
// firmware_main(board). Peripherals start on first use: the first call to
// usart(n), i2c(n), spi(n), can(n), pwm() or camera() enables its clock, pins
// and registers, so an image that never touches the CAN controller never
// waits for it (and runs under QEMU, which has no CAN, I2C, DMA or DCMI).
// A peripheral whose set-up failed is still returned; its calls report
// Status::closed, and the failure is counted in faults().
#include <cstdint>

#include "hal/board.hpp"
#include "hal/stm32f4/bxcan.hpp"
#include "hal/stm32f4/clocks.hpp"
#include "hal/stm32f4/dcmi_camera.hpp"
#include "hal/stm32f4/dwt_cycle_counter.hpp"
#include "hal/stm32f4/gpio_pins.hpp"
#include "hal/stm32f4/i2c_master.hpp"
#include "hal/stm32f4/pwm_timer.hpp"
#include "hal/stm32f4/spi_master.hpp"
#include "hal/stm32f4/systick_clock.hpp"
#include "hal/stm32f4/usart.hpp"

namespace hal::stm32f4 {

struct BoardFaults {
  ClockFaults clock;
  bool dwt_absent = false;         // CycleCounter falls back to SysTick cycles
  uint32_t usart_init_failures = 0;
  uint32_t i2c_init_failures = 0;
  uint32_t spi_init_failures = 0;
  uint32_t can_init_failures = 0;  // e.g. INAK timeout: no transceiver / no bus
  uint32_t pwm_init_failures = 0;
};

class Board final : public hal::Board {
 public:
  Board();
  void bring_up();

  hal::Clock& clock() override { return clock_; }
  hal::CycleCounter& cycles() override { return cycles_; }
  hal::Uart* usart(uint8_t n) override;
  hal::I2cMaster* i2c(uint8_t n) override;
  hal::SpiMaster* spi(uint8_t n) override;
  hal::CanBus* can(uint8_t n) override;
  hal::Gpio* gpio() override { return &gpio_; }
  hal::PwmOut* pwm() override;
  hal::Camera* camera() override;
  bool running() const override { return true; }  // a board runs until reset

  const ClockTree& clock_tree() const { return tree_; }
  // How sleep_until_us() waits (systick_clock.hpp); WFI unless told otherwise.
  void set_clock_idle(SysTickClock::Idle idle) { clock_.set_idle(idle); }
  const BoardFaults& faults() const { return faults_; }
  // Interrupts that fired without a handler (each was then disabled).
  uint32_t unexpected_interrupts() const;

  // Interrupt entry points (entry/interrupts.cpp).
  void on_systick() { clock_.on_tick(); }
  void on_usart_irq(uint8_t n) { usart_[n - 1].on_irq(); }
  void on_can1_rx0() { can1_.on_rx0_irq(); }
  void on_can1_sce() { can1_.on_sce_irq(); }
  void on_camera_dma() { camera_.on_dma_irq(); }
  void on_camera_dcmi() { camera_.on_dcmi_irq(); }

 private:
  ClockTree tree_;
  BoardFaults faults_;
  SysTickClock clock_;
  DwtCycleCounter cycles_{clock_};
  GpioPins gpio_;
  Usart usart_[6];
  I2cMasterPort i2c_[3];
  SpiMasterPort spi_[3];
  BxCan can1_;
  Tim1Pwm pwm_;
  DcmiCamera camera_{clock_};
  bool usart_started_[6] = {};
  bool i2c_started_[3] = {};
  bool spi_started_[3] = {};
  bool can_started_ = false;
  bool pwm_started_ = false;
};

}  // namespace hal::stm32f4
