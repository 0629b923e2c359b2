#pragma once
// A hal::Board assembled by a test from fakes and in-process adapters. Every
// peripheral the test does not wire answers nullptr, as an unwired board
// would. running() turns false once the clock passes stop_at_us.
#include <array>
#include <cstdint>

#include "hal/board.hpp"
#include "test_support/sim_clock.hpp"

namespace test_support {

class FakePwm final : public hal::PwmOut {
 public:
  static constexpr uint8_t kChannels = 8;
  hal::Status configure(uint32_t frame_rate_hz) override;
  uint8_t channels() const override { return kChannels; }
  void set_pulse_us(uint8_t channel, uint16_t pulse_us) override;
  uint16_t pulse_us(uint8_t channel) const override;
  uint32_t frame_rate_hz() const { return frame_rate_hz_; }

 private:
  uint32_t frame_rate_hz_ = 0;
  std::array<uint16_t, kChannels> pulse_us_{};
};

class FakeBoard final : public hal::Board {
 public:
  explicit FakeBoard(SimClock& clock) : clock_(clock), cycles_(clock) {}

  void set_usart(uint8_t n, hal::Uart* u) { usart_.at(n) = u; }
  void set_i2c(uint8_t n, hal::I2cMaster* m) { i2c_.at(n) = m; }
  void set_spi(uint8_t n, hal::SpiMaster* m) { spi_.at(n) = m; }
  void set_can(uint8_t n, hal::CanBus* c) { can_.at(n) = c; }
  void set_gpio(hal::Gpio* g) { gpio_ = g; }
  void set_pwm(hal::PwmOut* p) { pwm_ = p; }
  void set_camera(hal::Camera* c) { camera_ = c; }
  hal::TimeUs stop_at_us = UINT64_MAX;

  hal::Clock& clock() override { return clock_; }
  hal::CycleCounter& cycles() override { return cycles_; }
  hal::Uart* usart(uint8_t n) override { return n < usart_.size() ? usart_[n] : nullptr; }
  hal::I2cMaster* i2c(uint8_t n) override { return n < i2c_.size() ? i2c_[n] : nullptr; }
  hal::SpiMaster* spi(uint8_t n) override { return n < spi_.size() ? spi_[n] : nullptr; }
  hal::CanBus* can(uint8_t n) override { return n < can_.size() ? can_[n] : nullptr; }
  hal::Gpio* gpio() override { return gpio_; }
  hal::PwmOut* pwm() override { return pwm_; }
  hal::Camera* camera() override { return camera_; }
  bool running() const override { return clock_.now_us() < stop_at_us; }

 private:
  SimClock& clock_;
  SimCycleCounter cycles_;
  std::array<hal::Uart*, 7> usart_{};
  std::array<hal::I2cMaster*, 4> i2c_{};
  std::array<hal::SpiMaster*, 4> spi_{};
  std::array<hal::CanBus*, 3> can_{};
  hal::Gpio* gpio_ = nullptr;
  hal::PwmOut* pwm_ = nullptr;
  hal::Camera* camera_ = nullptr;
};

}  // namespace test_support
