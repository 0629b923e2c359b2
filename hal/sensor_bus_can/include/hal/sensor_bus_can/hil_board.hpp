#pragma once
// The hardware-in-the-loop variant of a board: the same hal::Board, except
// that the sensors' buses are the rig's. I2C1..3 and SPI1..3 and the radio's
// CE/IRQ pins become sensor-bus transactions on the board's CAN1
// (CanSensorBus); the motor outputs stay on the base board's PWM timer (the
// ESC pins keep their signal) and every pulse-width change is also reported
// on the bus as a protocols::MotorReport. USARTs, clock, camera, LEDs and
// CAN2 are the base board's. Firmware sees no difference: it asks the board
// for i2c(1) and gets a master whose far end is the rig.
#include <cstdint>

#include "hal/board.hpp"
#include "hal/sensor_bus_can/can_sensor_bus.hpp"

namespace hal::sensor_bus_can {

struct HilConfig {
  uint8_t node = protocols::sensor_node::flight_controller;
  uint8_t can = 1;                 // the base board's controller that carries the bus
  uint32_t bitrate_bps = 1000000;  // that bus's bit rate (the port's setting)
  uint32_t latency_us = 2000;      // the far side's allowance, per transaction (CanSensorBus)
  uint32_t i2c_hz = 400000;        // what clock_hz() reports for the tunnelled I2C
  uint32_t spi_hz = 5250000;       // and for the tunnelled SPI
  // SPI has no timeout of its own; the device's part of a transfer is bounded by this.
  uint32_t spi_timeout_us = 1000;
  uint32_t gpio_timeout_us = 1000;
};

class CanI2c final : public hal::I2cMaster {
 public:
  CanI2c(CanSensorBus& bus, protocols::SensorBusId id, uint32_t clock_hz) : bus_(bus), id_(id), clock_hz_(clock_hz) {}
  Status transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx, size_t n_rx,
                  uint32_t timeout_us) override;
  uint32_t clock_hz() const override { return clock_hz_; }

 private:
  CanSensorBus& bus_;
  protocols::SensorBusId id_;
  uint32_t clock_hz_;
};

class CanSpi final : public hal::SpiMaster {
 public:
  CanSpi(CanSensorBus& bus, protocols::SensorBusId id, uint32_t clock_hz, uint32_t timeout_us)
      : bus_(bus), id_(id), clock_hz_(clock_hz), timeout_us_(timeout_us) {}
  Status transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) override;
  uint32_t clock_hz() const override { return clock_hz_; }

 private:
  CanSensorBus& bus_;
  protocols::SensorBusId id_;
  uint32_t clock_hz_;
  uint32_t timeout_us_;
};

// The radio's CE and IRQ are the nRF24L01's pins, so they go where the
// radio is (the rig's server routes them to its emulator); the LEDs are the
// board's own. A tunnelled operation that fails is counted; a failed read
// returns the level last written (CE) or high (IRQ idle, active low).
class HilGpio final : public hal::Gpio {
 public:
  HilGpio(CanSensorBus& bus, hal::Gpio* local, uint32_t timeout_us) : bus_(bus), local_(local), timeout_us_(timeout_us) {}
  void write(Pin pin, bool high) override;
  bool read(Pin pin) const override;
  uint32_t faults() const { return faults_; }
  static bool tunnelled(Pin pin) { return pin == Pin::radio_ce || pin == Pin::radio_irq; }

 private:
  CanSensorBus& bus_;
  hal::Gpio* local_;
  uint32_t timeout_us_;
  bool last_written_[static_cast<size_t>(Pin::count)] = {};
  mutable uint32_t faults_ = 0;
};

// The base board's PWM timer, reporting: after a write to the last reported
// channel (the FC writes channels 0..3 in order each control cycle) the
// widths the timer now holds go out as a MotorReport, at most once per PWM
// frame (the ESCs cannot see a change sooner) and only when they differ from
// the last report; one held back by that, or by every mailbox being busy,
// goes with the next write of the last channel.
class ReportingPwm final : public hal::PwmOut {
 public:
  ReportingPwm(CanSensorBus& bus, hal::PwmOut* local) : bus_(bus), local_(local) {}
  Status configure(uint32_t frame_rate_hz) override;
  uint8_t channels() const override { return local_ != nullptr ? local_->channels() : 0; }
  void set_pulse_us(uint8_t channel, uint16_t pulse_us) override;
  uint16_t pulse_us(uint8_t channel) const override { return local_ != nullptr ? local_->pulse_us(channel) : 0; }

  uint32_t reports_sent() const { return reports_sent_; }
  uint32_t reports_deferred() const { return reports_deferred_; }  // mailboxes busy at the time

 private:
  void maybe_report();

  CanSensorBus& bus_;
  hal::PwmOut* local_;
  uint32_t frame_us_ = 0;  // 0 until configured: nothing is reported before
  bool have_sent_ = false;
  hal::TimeUs last_sent_us_ = 0;
  uint16_t sent_[protocols::kMotorReportChannels] = {};
  uint8_t sequence_ = 0;
  uint32_t reports_sent_ = 0;
  uint32_t reports_deferred_ = 0;
};

class HilBoard final : public hal::Board {
 public:
  // base: the port's board. Its CAN controller config.can starts here; when
  // it does not exist, the tunnelled peripherals are absent (nullptr) and
  // pwm() is the base board's, unreported.
  HilBoard(hal::Board& base, const HilConfig& config);

  hal::Clock& clock() override { return base_.clock(); }
  hal::CycleCounter& cycles() override { return base_.cycles(); }
  hal::Uart* usart(uint8_t n) override { return base_.usart(n); }
  hal::I2cMaster* i2c(uint8_t n) override;
  hal::SpiMaster* spi(uint8_t n) override;
  hal::CanBus* can(uint8_t n) override;
  hal::Gpio* gpio() override;
  hal::PwmOut* pwm() override;
  hal::Camera* camera() override { return base_.camera(); }
  bool running() const override { return base_.running(); }

  const CanSensorBus* bus() const { return bus_ok_ ? &bus_ : nullptr; }
  const HilGpio& hil_gpio() const { return gpio_; }
  const ReportingPwm& reporting_pwm() const { return pwm_; }

 private:
  hal::Board& base_;
  HilConfig config_;
  hal::CanBus* can_;
  bool bus_ok_;
  // A CanBus that refuses everything, for the members' references when the
  // base board has no such controller (then none of them is handed out).
  class NoCan final : public hal::CanBus {
   public:
    Status send(const CanFrame&) override { return Status::closed; }
    bool receive(CanFrame&) override { return false; }
    CanStats stats() const override { return {}; }
  } no_can_;
  CanSensorBus bus_;
  CanI2c i2c_[3];
  CanSpi spi_[3];
  HilGpio gpio_;
  ReportingPwm pwm_;
};

}  // namespace hal::sensor_bus_can
