#include "helpers/sim_vehicle.hpp"

#include <cmath>

namespace fc_test {

void DetectorStream::emit_due(uint64_t up_to_us, test_support::FakeUart& uart) {
  while (next_us <= up_to_us) {
    if (enabled) {
      protocols::LgmdResult r;
      r.seq = seq++;
      r.capture_time_us = next_us;
      r.collision = collision;
      r.spike = collision;
      r.escape = collision ? escape : protocols::EscapeCommand::none;
      r.kappa = collision ? 200.0f : 20.0f;
      r.processing_time_us = 2000;
      std::vector<uint8_t> bytes(protocols::kDetectorLinkMaxFrameBytes);
      bytes.resize(protocols::encode_lgmd_result(r, bytes.data(), bytes.size()));
      if (mangle) mangle(bytes);
      // processing, then 10 bits per byte at 115200 baud
      const uint64_t start = next_us + r.processing_time_us;
      for (size_t i = 0; i < bytes.size(); ++i) uart.inject(&bytes[i], 1, start + (i + 1) * 1000000ull * 10 / 115200);
    }
    next_us += period_us;
  }
}

SimVehicle::SimVehicle(const fc::Params& params, const fc::mission::Mission& mission, uint64_t seed,
                       const std::function<void(SimVehicle&)>& before_boot)
    : imu(seed * 11 + 1),
      flow(seed * 11 + 2),
      ranger(seed * 11 + 3),
      radio(seed * 11 + 4),
      i2c(i2c_bus, clock),
      spi(clock),
      gpio(clock),
      detector_uart(clock, 115200),
      console_uart(clock, 115200),
      board(clock) {
  i2c_bus.attach(imu);
  i2c_bus.attach(flow);
  i2c_bus.attach(ranger);
  spi.attach(0, radio);
  gpio.wire_output(hal::Pin::radio_ce, radio, emulators::nrf24l01::kPinCe);
  gpio.wire_input(hal::Pin::radio_irq, radio, emulators::nrf24l01::kPinIrq);
  board.set_i2c(1, &i2c);
  board.set_spi(1, &spi);
  board.set_gpio(&gpio);
  board.set_usart(2, &detector_uart);
  board.set_usart(3, &console_uart);
  board.set_pwm(&pwm);
  clock.set_stepper([this](uint64_t from, uint64_t to) { physics(from, to); });

  physics(0, 0);
  if (before_boot) before_boot(*this);
  fc = std::make_unique<fc::FlightController>(board, params, mission);
  fc->init();
  // the operator arms it from the console, as on a real board
  const uint8_t arm[] = {'a', 'r', 'm', '\n'};
  console_uart.inject(arm, sizeof arm, clock.now_us());
}

void SimVehicle::physics(uint64_t, uint64_t to_us) {
  while (physics_us_ + 1000 <= to_us || physics_us_ == 0) {
    std::array<uint16_t, 4> pulses{};
    for (uint8_t i = 0; i < 4; ++i) pulses[i] = pwm.pulse_us(i);
    quad.set_pulses(pulses);
    quad.step(0.001);
    physics_us_ += 1000;
    const V3 f = quad.specific_force_body();
    imu.set_specific_force({f.x, f.y, f.z});
    imu.set_angular_rate({quad.rate.x, quad.rate.y, quad.rate.z});
    const V3 vb = quad.attitude.rotate_inverse(quad.velocity);
    const double cos_tilt = quad.attitude.rotate({0, 0, 1}).z;
    emulators::px4flow::FlowState st;
    st.body_velocity_mps = {vb.x, vb.y, vb.z};
    st.body_rate_radps = {quad.rate.x, quad.rate.y, quad.rate.z};
    st.height_m = quad.position.z;
    st.tilt_cos = cos_tilt;
    flow.set_state(physics_us_, st);
    ranger.set_range_m(cos_tilt > 0.1 ? quad.position.z / cos_tilt : 10.0);
    detector.emit_due(physics_us_, detector_uart);
    if (each_ms) each_ms(*this);
  }
}

void SimVehicle::run_until_us(uint64_t t_us) {
  while (clock.now_us() < t_us) fc->cycle();
}

bool SimVehicle::run_until(const std::function<bool()>& pred, double max_s) {
  const uint64_t deadline = clock.now_us() + static_cast<uint64_t>(max_s * 1e6);
  while (clock.now_us() < deadline) {
    fc->cycle();
    if (pred()) return true;
  }
  return false;
}

}  // namespace fc_test
