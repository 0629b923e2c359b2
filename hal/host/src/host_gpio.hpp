#pragma once
// GPIO of the host port. Output edges are listed in Done with their
// simulated time; with a sensor bus (--gpio=canM) writes and reads also
// travel as gpio_write / gpio_read transactions so that a device emulator
// sees them in order with its SPI traffic. Without one, input pins follow the
// edges a Grant names.
#include <array>
#include <vector>

#include "hal/gpio.hpp"
#include "quantum_participant.hpp"

namespace hal::host {

class SensorBusMaster;

class HostGpio final : public hal::Gpio, public QuantumParticipant {
 public:
  static constexpr size_t kPins = static_cast<size_t>(Pin::count);

  HostGpio(const hal::Clock& clock, SensorBusMaster* bus) : clock_(clock), bus_(bus) {}

  void write(Pin pin, bool high) override;
  bool read(Pin pin) const override;

  bool on_grant(const protocols::lockstep::Grant& grant, std::string& error) override;
  void on_flush(TimeUs now_us, protocols::lockstep::Done* done) override;
  uint32_t faults() const { return faults_; }

 private:
  const hal::Clock& clock_;
  SensorBusMaster* bus_;
  std::array<bool, kPins> out_level_{};
  mutable std::array<bool, kPins> in_level_{};
  std::array<bool, kPins> is_input_{};
  mutable std::vector<protocols::lockstep::PinEvent> pending_inputs_;
  std::vector<protocols::lockstep::PinEvent> output_edges_;
  mutable uint32_t faults_ = 0;
};

}  // namespace hal::host
