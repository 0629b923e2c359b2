#pragma once
// An in-process board for the detector firmware: simulated time, the OV7670
// emulator on I2C2, a DCMI port fed by the video stimulus injector, and a
// USART1 whose 64-byte FIFO drains at its baud. Everything happens inside
// Clock::sleep_until_us(), so a test runs the firmware's own loop
// (Detector::run or firmware_main) and reads what came out of the line.
#include <cstdint>
#include <deque>
#include <vector>

#include "emulators/bus/i2c_bus.hpp"
#include "emulators/camera/ov7670.hpp"
#include "emulators/camera/stimulus_injector.hpp"
#include "hal/board.hpp"
#include "protocols/detector_link.hpp"

namespace detector_test {

class DetectorBench;

class BenchClock final : public hal::Clock {
 public:
  explicit BenchClock(DetectorBench& bench) : bench_(bench) {}
  hal::TimeUs now_us() const override { return now_us_; }
  void sleep_until_us(hal::TimeUs t_us) override;
  hal::TimeUs now_us_ = 0;

 private:
  DetectorBench& bench_;
};

class BenchCycles final : public hal::CycleCounter {
 public:
  explicit BenchCycles(const hal::Clock& c) : clock_(c) {}
  uint32_t cycles() const override { return static_cast<uint32_t>(clock_.now_us() * 168u); }
  uint32_t cycles_per_second() const override { return 168'000'000u; }

 private:
  const hal::Clock& clock_;
};

// SCCB at 100 kHz: each transaction takes its bits' time (9 bits per byte
// plus start/stop), a stuck bus the caller's timeout.
class BenchSccb final : public hal::I2cMaster {
 public:
  BenchSccb(emulators::bus::I2cBus& bus, BenchClock& clock) : bus_(bus), clock_(clock) {}
  hal::Status transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx, size_t n_rx,
                       uint32_t timeout_us) override;
  uint32_t clock_hz() const override { return 100'000; }

 private:
  emulators::bus::I2cBus& bus_;
  BenchClock& clock_;
};

class BenchCamera final : public hal::Camera {
 public:
  hal::Status start(const hal::CameraFormat& format) override;
  void stop() override { started_ = false; }
  bool acquire(hal::FrameView& out) override;
  void release() override { held_ = false; }
  hal::CameraStats stats() const override { return stats_; }

  // The rig side: a frame completes (VSYNC) at captured_us.
  void deliver(const std::vector<uint8_t>& bytes, const emulators::camera::SensorMode& mode,
               hal::TimeUs captured_us);
  bool started() const { return started_; }
  uint32_t starts() const { return starts_; }

 private:
  struct Slot {
    std::vector<uint8_t> bytes;
    hal::FrameView view;
    bool fresh = false;
  };
  bool started_ = false;
  bool held_ = false;
  uint32_t starts_ = 0;
  uint32_t sequence_ = 0;
  hal::CameraFormat format_{};
  Slot slots_[2];
  int newest_ = -1;
  int held_slot_ = -1;
  hal::CameraStats stats_{};
};

struct LineByte {
  uint8_t byte;
  hal::TimeUs done_us;  // end of its stop bit
};

class BenchUart final : public hal::Uart {
 public:
  static constexpr size_t kFifoBytes = 64;
  BenchUart(const BenchClock& clock, uint32_t baud) : clock_(clock), baud_(baud) {}
  size_t write(const uint8_t* data, size_t n) override;
  size_t read(uint8_t* data, size_t n) override;
  size_t tx_free() const override { return kFifoBytes - fifo_.size(); }
  uint32_t baud() const override { return baud_; }
  hal::Status state() const override { return hal::Status::ok; }
  hal::UartStats stats() const override { return stats_; }
  // Moves the bytes finished by t_us onto the line.
  void drain_to(hal::TimeUs t_us);
  const std::vector<LineByte>& line() const { return line_; }
  // The other direction: bytes arriving from the FC, the first complete at
  // first_us and one every byte time after it (readable once complete).
  void receive(const std::vector<uint8_t>& bytes, hal::TimeUs first_us);

 private:
  std::deque<LineByte> rx_;
  hal::TimeUs byte_us() const { return 10'000'000ull / baud_; }
  const BenchClock& clock_;
  uint32_t baud_;
  std::deque<uint8_t> fifo_;
  hal::TimeUs shifting_done_us_ = 0;  // when the byte at the front finishes
  std::vector<LineByte> line_;
  hal::UartStats stats_{};
};

class DetectorBench final : public hal::Board {
 public:
  DetectorBench(emulators::camera::FrameSource& source, emulators::camera::InjectorOptions options,
                uint32_t baud = 115200);

  hal::Clock& clock() override { return clock_; }
  hal::CycleCounter& cycles() override { return cycles_; }
  hal::Uart* usart(uint8_t n) override { return n == 1 ? &uart_ : nullptr; }
  hal::I2cMaster* i2c(uint8_t n) override { return n == 2 ? &sccb_ : nullptr; }
  hal::SpiMaster* spi(uint8_t) override { return nullptr; }
  hal::CanBus* can(uint8_t) override { return nullptr; }
  hal::Gpio* gpio() override { return nullptr; }
  hal::PwmOut* pwm() override { return nullptr; }
  hal::Camera* camera() override { return &camera_; }
  bool running() const override { return clock_.now_us() < stop_at_us && !stop_now; }

  // Runs the rig's side up to t_us (frames due, line bytes).
  void advance_to(hal::TimeUs t_us);

  emulators::camera::Ov7670& sensor() { return sensor_; }
  BenchUart& uart() { return uart_; }
  BenchCamera& camera_port() { return camera_; }
  const emulators::camera::StimulusInjector& injector() const { return injector_; }
  // VSYNC times of the frames handed to the port, in order (sequence = index + 1).
  const std::vector<hal::TimeUs>& frame_times() const { return frame_times_; }

  hal::TimeUs stop_at_us = 10'000'000;
  bool stop_now = false;
  bool stop_at_end_of_stimulus = true;
  uint32_t grace_frames = 2;  // frame periods to keep running after the stimulus ends

 private:
  BenchClock clock_;
  BenchCycles cycles_;
  emulators::camera::Ov7670 sensor_;
  emulators::bus::I2cBus bus_;
  BenchSccb sccb_;
  BenchCamera camera_;
  BenchUart uart_;
  emulators::camera::StimulusInjector injector_;
  bool stimulus_ended_ = false;
  std::vector<uint8_t> frame_bytes_;
  std::vector<hal::TimeUs> frame_times_;
};

// Everything the firmware said, decoded, with the time its last byte left.
struct Decoded {
  std::vector<protocols::LgmdResult> results;
  std::vector<hal::TimeUs> result_done_us;
  std::vector<protocols::Heartbeat> heartbeats;
  std::vector<hal::TimeUs> heartbeat_done_us;
  std::vector<protocols::LgmdParamAck> acks;
  std::vector<hal::TimeUs> ack_done_us;
  protocols::DetectorLinkStats stats{};
};
Decoded decode_line(const std::vector<LineByte>& line);

}  // namespace detector_test
