#include "hal/sensor_bus_can/hil_board.hpp"

namespace hal::sensor_bus_can {

using protocols::BusReply;
using protocols::SensorBusId;
using protocols::SensorOp;

Status CanI2c::transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx, size_t n_rx,
                        uint32_t timeout_us) {
  if (addr7 > 0x7F || (n_tx > 0 && tx == nullptr) || (n_rx > 0 && rx == nullptr)) return Status::bad_arg;
  return to_status(bus_.transact(SensorOp::i2c_transfer, id_, addr7, tx, n_tx, rx, n_rx, timeout_us));
}

Status CanSpi::transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) {
  uint8_t scratch[protocols::kSensorMaxDataBytes];
  if (n == 0 || n > protocols::kSensorMaxDataBytes) return Status::bad_arg;
  return to_status(
      bus_.transact(SensorOp::spi_transfer, id_, cs, tx, n, rx != nullptr ? rx : scratch, n, timeout_us_));
}

void HilGpio::write(Pin pin, bool high) {
  const auto i = static_cast<size_t>(pin);
  if (i >= static_cast<size_t>(Pin::count)) {
    ++faults_;
    return;
  }
  if (!tunnelled(pin)) {
    if (local_ != nullptr) local_->write(pin, high);
    return;
  }
  last_written_[i] = high;
  const uint8_t level = high ? 1 : 0;
  if (bus_.transact(SensorOp::gpio_write, SensorBusId::gpio, static_cast<uint8_t>(i), &level, 1, nullptr, 0,
                    timeout_us_) != BusReply::ack)
    ++faults_;
}

bool HilGpio::read(Pin pin) const {
  const auto i = static_cast<size_t>(pin);
  if (i >= static_cast<size_t>(Pin::count)) {
    ++faults_;
    return false;
  }
  if (!tunnelled(pin)) return local_ != nullptr && local_->read(pin);
  uint8_t level = 0;
  if (bus_.transact(SensorOp::gpio_read, SensorBusId::gpio, static_cast<uint8_t>(i), nullptr, 0, &level, 1,
                    timeout_us_) != BusReply::ack) {
    ++faults_;
    return pin == Pin::radio_irq ? true : last_written_[i];
  }
  return level != 0;
}

Status ReportingPwm::configure(uint32_t frame_rate_hz) {
  if (local_ == nullptr) return Status::closed;
  const Status s = local_->configure(frame_rate_hz);
  if (s == Status::ok && frame_rate_hz > 0) frame_us_ = (1000000u + frame_rate_hz - 1) / frame_rate_hz;
  return s;
}

void ReportingPwm::set_pulse_us(uint8_t channel, uint16_t pulse_us) {
  if (local_ == nullptr) return;
  local_->set_pulse_us(channel, pulse_us);
  const uint8_t n = channels() < protocols::kMotorReportChannels ? channels()
                                                                 : static_cast<uint8_t>(protocols::kMotorReportChannels);
  // Only after the last channel: a report mid-update would pair this
  // cycle's first widths with the last cycle's others.
  if (frame_us_ != 0 && n != 0 && channel + 1u == n) maybe_report();
}

void ReportingPwm::maybe_report() {
  const uint8_t n = channels() < protocols::kMotorReportChannels ? channels()
                                                                 : static_cast<uint8_t>(protocols::kMotorReportChannels);
  protocols::MotorReport r;
  r.node = bus_.node();
  bool changed = !have_sent_;
  for (uint8_t i = 0; i < n; ++i) {
    r.pulse_us[i] = local_->pulse_us(i);
    if (r.pulse_us[i] != sent_[i]) changed = true;
  }
  if (!changed) return;
  const hal::TimeUs now = bus_.clock().now_us();
  if (have_sent_ && now - last_sent_us_ < frame_us_) {
    return;  // within this PWM frame: the next complete write after it sends the widths
  }
  r.sequence = sequence_;
  if (!bus_.post(protocols::encode_motor_report(r))) {
    ++reports_deferred_;
    return;
  }
  ++sequence_;
  ++reports_sent_;
  have_sent_ = true;
  last_sent_us_ = now;
  for (uint8_t i = 0; i < protocols::kMotorReportChannels; ++i) sent_[i] = r.pulse_us[i];
}

namespace {
constexpr SensorBusId kI2cIds[3] = {SensorBusId::i2c1, SensorBusId::i2c2, SensorBusId::i2c3};
constexpr SensorBusId kSpiIds[3] = {SensorBusId::spi1, SensorBusId::spi2, SensorBusId::spi3};
}  // namespace

HilBoard::HilBoard(hal::Board& base, const HilConfig& config)
    : base_(base),
      config_(config),
      can_(base.can(config.can)),
      bus_ok_(can_ != nullptr),
      bus_(can_ != nullptr ? *can_ : static_cast<hal::CanBus&>(no_can_), base.clock(), config.node,
           config.bitrate_bps, config.latency_us),
      i2c_{{bus_, kI2cIds[0], config.i2c_hz}, {bus_, kI2cIds[1], config.i2c_hz}, {bus_, kI2cIds[2], config.i2c_hz}},
      spi_{{bus_, kSpiIds[0], config.spi_hz, config.spi_timeout_us},
           {bus_, kSpiIds[1], config.spi_hz, config.spi_timeout_us},
           {bus_, kSpiIds[2], config.spi_hz, config.spi_timeout_us}},
      gpio_(bus_, base.gpio(), config.gpio_timeout_us),
      pwm_(bus_, base.pwm()) {}

hal::I2cMaster* HilBoard::i2c(uint8_t n) { return bus_ok_ && n >= 1 && n <= 3 ? &i2c_[n - 1] : nullptr; }
hal::SpiMaster* HilBoard::spi(uint8_t n) { return bus_ok_ && n >= 1 && n <= 3 ? &spi_[n - 1] : nullptr; }
// The bus's controller belongs to the tunnel: a second user would take its
// responses out of the FIFO.
hal::CanBus* HilBoard::can(uint8_t n) { return n == config_.can ? nullptr : base_.can(n); }
hal::Gpio* HilBoard::gpio() { return bus_ok_ ? static_cast<hal::Gpio*>(&gpio_) : base_.gpio(); }
hal::PwmOut* HilBoard::pwm() { return bus_ok_ ? static_cast<hal::PwmOut*>(&pwm_) : base_.pwm(); }

}  // namespace hal::sensor_bus_can
