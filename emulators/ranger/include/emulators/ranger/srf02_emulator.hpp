#pragma once
// Devantech SRF02 ultrasonic ranger emulator (SRF02 technical specification,
// I2C mode). Registers:
//   read  0: software revision        write 0: command
//   read  1: unused, reads 0x80
//   read  2,3: range high, low byte (unit chosen by the last command)
//   read  4,5: autotune minimum range high, low (cm)
// Commands: 0x50 range in inches, 0x51 in centimetres, 0x52 in microseconds.
// A ranging takes 65 ms, during which the SRF02 "will not respond to any I2C
// activity": every transaction gets an address NACK. A range beyond the
// maximum (no echo) reads 0; closer than the minimum reads the minimum.
//
// Physical face: set_range_m(true distance along the beam) and noise; the
// reading uses the range at the end of the ranging (the echo returns then).
//
// Faults: wrong identity (register 1 reads 0x00), no answer (NACK always),
// bus stuck, frozen data (rangings complete but the result never changes).
#include <cstdint>
#include <random>

#include "emulators/bus/targets.hpp"

namespace emulators::ranger {

enum class Srf02Command : uint8_t { range_inch = 0x50, range_cm = 0x51, range_us = 0x52 };
static_assert(sizeof(Srf02Command) == 1, "one command byte");

struct Srf02Params {
  uint8_t software_revision = 6;
  uint64_t ranging_time_us = 65000;   // datasheet: ranging completes within 65 ms
  double min_range_m = 0.16;          // datasheet: ~16 cm minimum (autotune)
  double max_range_m = 6.0;           // datasheet: 6 m
  double noise_sd_m = 0.01;           // one centimetre (the reading's resolution)
  double speed_of_sound_mps = 343.0;
};

struct Srf02Faults {
  bool wrong_identity = false;
  bool no_answer = false;
  bool bus_stuck = false;
  bool frozen_data = false;
};

class Srf02Emulator final : public bus::I2cTarget {
 public:
  explicit Srf02Emulator(uint64_t seed, uint8_t address7 = 0x70) : address7_(address7), rng_(seed) {}

  // --- physical face ---
  void set_range_m(double range_m) { range_m_ = range_m; }
  Srf02Params& params() { return params_; }
  Srf02Faults& faults() { return faults_; }
  uint32_t rangings() const { return rangings_; }

  // --- wire face ---
  uint8_t address7() const override { return address7_; }
  bus::Reply transfer(bus::TimeUs now_us, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                      size_t n_rx) override;

 private:
  void finish_ranging();
  uint8_t read_register(uint8_t reg) const;

  uint8_t address7_;
  Srf02Params params_{};
  Srf02Faults faults_{};
  std::mt19937_64 rng_;
  double range_m_ = 1.0;

  bool ranging_ = false;
  bus::TimeUs ranging_done_us_ = 0;
  Srf02Command pending_ = Srf02Command::range_cm;
  uint16_t result_ = 0;
  uint8_t pointer_ = 0;
  uint32_t rangings_ = 0;
};

}  // namespace emulators::ranger
