#pragma once
// An OV7670 camera sensor, seen from its two faces.
//
// Wire face (emulators::bus::I2cTarget, 7-bit address 0x21): SCCB as the
// datasheet describes it. A 3-phase write is {sub-address, value}; a 2-phase
// write {sub-address} sets the read pointer; a 2-phase read returns one byte
// at the pointer. The HAL's combined write-then-read of one byte is accepted
// as the two. Multi-byte writes or reads are not SCCB and are refused
// (nack_data). Writing COM7 bit7 resets every register to its datasheet
// default; for kResetSettleUs afterwards the sensor does not answer (the
// datasheet asks the host to wait 1 ms), which a careless driver notices.
//
// Physical face: mode() says what the sensor streams for the registers as
// written (size, pixel format and byte order, frame period from XCLK, PLL and
// prescaler); streaming() says whether frames flow at all. The video
// stimulus injector (stimulus_injector.hpp) asks both before it renders a frame.
//
// Fault knobs: the device may be absent (NACKs its address), hold the bus
// (stuck: the master times out), report another product id, or stop
// streaming after a given number of frames.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "emulators/bus/targets.hpp"
#include "emulators/camera/ov7670_registers.hpp"

namespace emulators::camera {

// The byte order of one YUV422 pixel pair on the DCMI data lines.
enum class YuvOrder : uint8_t { yuyv, yvyu, uyvy, vyuy };

enum class SensorFormat : uint8_t { yuv422, rgb565 };

struct SensorMode {
  bool supported = false;
  std::string why_unsupported;  // empty when supported
  uint16_t width = 0;
  uint16_t height = 0;
  SensorFormat format = SensorFormat::yuv422;
  YuvOrder yuv_order = YuvOrder::yuyv;
  uint32_t frame_period_us = 0;
};

enum class Ov7670Fault : uint8_t {
  none = 0,
  absent,      // nobody answers 0x21: every transaction is nack_address
  stuck,       // SCL held low: every transaction is stuck
  wrong_id,    // answers, but PID/VER read 0x77/0x21 (another sensor)
};

struct SccbWrite {
  bus::TimeUs time_us = 0;
  uint8_t reg = 0;
  uint8_t value = 0;
};

struct Ov7670Stats {
  uint32_t writes = 0;
  uint32_t reads = 0;
  uint32_t resets = 0;
  uint32_t refused = 0;  // transactions not acknowledged (settling, malformed, faults)
};

class Ov7670 final : public bus::I2cTarget {
 public:
  static constexpr uint32_t kDefaultXclkHz = 24'000'000;  // STM32 MCO from a 24 MHz source
  static constexpr bus::TimeUs kResetSettleUs = 1000;     // datasheet: wait 1 ms after reset

  explicit Ov7670(uint32_t xclk_hz = kDefaultXclkHz);

  // --- wire face ---
  uint8_t address7() const override { return ov7670::kAddress7; }
  bus::Reply transfer(bus::TimeUs now_us, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                      size_t n_rx) override;

  // --- physical face ---
  SensorMode mode() const;
  // False once stop_streaming_after() frames have been taken, or while the
  // device is absent/stuck.
  bool streaming() const;
  // Called by the injector for every frame it delivers.
  void count_frame() { ++frames_delivered_; }
  uint32_t frames_delivered() const { return frames_delivered_; }
  uint32_t xclk_hz() const { return xclk_hz_; }
  // Time of the last register write (the injector starts the frame schedule
  // after configuration settles); 0 if none.
  bus::TimeUs last_write_us() const { return last_write_us_; }
  // Time of the last transaction of any kind (reads too); 0 if none.
  bus::TimeUs last_access_us() const { return last_access_us_; }

  // --- fault knobs ---
  void set_fault(Ov7670Fault f) { fault_ = f; }
  Ov7670Fault fault() const { return fault_; }
  // 0 = never stop.
  void stop_streaming_after(uint32_t frames) { stop_after_frames_ = frames; }

  // --- inspection (tests, rig logs) ---
  uint8_t peek(uint8_t r) const { return regs_[r]; }
  const std::vector<SccbWrite>& write_log() const { return write_log_; }
  Ov7670Stats stats() const { return stats_; }
  void reset_registers();

 private:
  bus::Reply write(bus::TimeUs now_us, uint8_t r, uint8_t value);
  uint8_t read(uint8_t r) const;

  uint32_t xclk_hz_;
  std::array<uint8_t, 256> regs_{};
  uint8_t pointer_ = 0;
  bus::TimeUs settle_until_us_ = 0;
  bus::TimeUs last_write_us_ = 0;
  bus::TimeUs last_access_us_ = 0;
  Ov7670Fault fault_ = Ov7670Fault::none;
  uint32_t stop_after_frames_ = 0;
  uint32_t frames_delivered_ = 0;
  std::vector<SccbWrite> write_log_;
  Ov7670Stats stats_{};
};

const char* to_string(YuvOrder o);
const char* to_string(SensorFormat f);

}  // namespace emulators::camera
