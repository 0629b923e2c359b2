#pragma once
// A board image (.elf) running in the STM32F407 emulator, as a firmware
// endpoint of lockstep trials (rig::endpoint::FirmwareEndpoint).
//
// Synchronous: begin_quantum() runs the emulator to the quantum's end in the
// caller's thread, so waiting() is false as soon as it returns and
// poll_fds() adds nothing; a Lockstep with host processes runs the board's
// quantum first, then waits for the processes. Nothing depends on wall time:
// the same image and the same deliveries give the same Done every run.
//
// Far sides: USART bytes delivered with deliver_usart() enter the USART's RX
// line one frame time before the time given for each (the time its stop bit
// ends, as the lockstep runs carry it), so each lands in RDR at that time;
// bytes the image sends come back as tx runs with the times their stop bits
// ended (rounded down to the microsecond). TIM1 channel changes come back as
// PWM events (channel 0..3, the high time in whole microseconds, the time
// the waveform starts rounded up to the microsecond; 0 when the output is
// not driven). The emulator has no bxCAN far side here: the Done's CAN
// counts are 0, and a frame the image sends is never ACKed. I2C devices are
// attached by the caller to machine().i2c(n) (see I2cTargetDevices).
#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "emulators/stm32f4/machine.hpp"
#include "rig/endpoint/firmware_endpoint.hpp"

namespace rig::board {

struct BoardEndpointConfig {
  std::string name;        // in every message ("fc", "detector")
  std::string image_path;  // the .elf
  emulators::stm32f4::MachineConfig machine;
};

class BoardEndpoint final : public endpoint::FirmwareEndpoint {
 public:
  // Loads the image (throws std::runtime_error naming the file and why when
  // it cannot be read or loaded).
  explicit BoardEndpoint(BoardEndpointConfig config);

  emulators::stm32f4::Machine& machine() { return machine_; }
  const std::string& image_path() const { return config_.image_path; }

  // FirmwareEndpoint
  const std::string& name() const override { return config_.name; }
  const char* kind() const override { return "board"; }
  bool alive() const override;
  double cpu_s() const override { return cpu_s_; }
  const std::string& stderr_text() override { return semihost_text_; }
  void set_bus_handler(endpoint::BusHandler handler) override { bus_handler_ = std::move(handler); }
  bool deliver_usart(uint8_t usart, const uint8_t* data, size_t n, endpoint::TimeUs first_us,
                     uint32_t spacing_ns, std::string& error, uint8_t line_flags = 0) override;
  void deliver_frame(const protocols::lockstep::FrameEvent& frame) override;
  bool begin_quantum(endpoint::TimeUs end_us, endpoint::QuantumResult& failure) override;
  bool grant_ahead(endpoint::TimeUs end_us, endpoint::QuantumResult& failure) override;
  bool granted_ahead() const override { return false; }
  bool collect_ahead(endpoint::TimeUs end_us, endpoint::QuantumResult& failure) override;
  bool waiting() const override { return false; }
  void poll_fds(std::vector<pollfd>&) const override {}
  void service(const pollfd*) override {}
  bool ring_ready() const override { return false; }
  bool ringed() const override { return false; }
  void arm_rings(bool) override {}
  void on_deadline() override {}
  endpoint::QuantumResult take_result() override;
  uint32_t reply_timeout_ms() const override { return 0; }
  endpoint::QuantumResult shutdown() override;

  uint64_t frames_ignored() const { return frames_ignored_; }

 private:
  struct RxByte {
    uint8_t usart;
    uint8_t value;
    uint64_t complete_ps;  // stop bit ends here
    uint8_t line_flags;    // protocols::lockstep::kLine*
  };
  bool run_to(uint64_t t_ps, endpoint::QuantumResult& failure);
  bool failed(endpoint::QuantumResult& failure);
  void add_tx(uint8_t usart, const emulators::stm32f4::TxByte& b);

  BoardEndpointConfig config_;
  emulators::stm32f4::Machine machine_;
  endpoint::BusHandler bus_handler_;
  std::deque<RxByte> rx_;  // by time, per deliver_usart order within a USART
  std::array<std::vector<emulators::stm32f4::TxByte>, 6> tx_;
  std::vector<protocols::lockstep::PwmEvent> pwm_;
  endpoint::QuantumResult result_;
  uint32_t sequence_ = 0;
  double cpu_s_ = 0.0;
  std::string semihost_text_;
  uint64_t frames_ignored_ = 0;
};

}  // namespace rig::board
