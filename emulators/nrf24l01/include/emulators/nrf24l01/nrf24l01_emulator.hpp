#pragma once
// nRF24L01 emulator in PTX role, with the ground station it talks to.
//
// Wire face (SpiTarget): every transaction clocks out STATUS first; the
// register file keeps the reset values of PS 9.1; a 3-deep TX FIFO of
// 32-byte payloads. With PWR_UP set, PRIM_RX clear and CE high the radio
// sends the FIFO's payloads one after another: 130 us PLL settling, then the
// packet's air time at the configured rate (preamble 1, address, payload,
// CRC bytes, 9 control bits). With auto-acknowledge on pipe 0 the packet
// is delivered only if the ground station hears it (same channel, address
// and data rate, in range, not lost); otherwise it is resent after the
// ARD delay up to ARC times, then MAX_RT is raised and the payload stays in
// the FIFO (PS 7.4). IRQ (output pin kPinIrq) is low while an unmasked
// STATUS flag is set. Writing 1 to a STATUS flag clears it.
//
// Byte-level face (bus::SpiStreamTarget), for an emulated MCU's SPI master
// framed by its chip-select GPIO: STATUS is latched at the chip select's
// falling edge (it is on MISO before the first clock), a register read's
// data is taken when the command byte has been clocked in, and what a
// command writes (registers, a payload, a flush) takes effect at the rising
// edge. transfer() is select, exchange of each byte and deselect at one time.
//
// Physical face: the ground station (sink) with its channel, address, data
// rate, range knob and a seeded per-attempt loss probability; received()
// lists every payload it got, with the simulated time it arrived.
//
// Air: an optional AirPath sees every attempt the station could hear and
// may spoil it (the rig puts its link fault model there); a spoilt attempt
// fails the station's CRC, so it is not received and not acknowledged, and
// the radio retries as it would over a noisy channel.
//
// Faults: disconnected (MISO reads 0xFF, nothing changes), dead chip
// (registers read 0x00 and keep nothing: "wrong identity" for a part that
// has no ID register), stuck (transmissions never finish: no TX_DS/MAX_RT).
#include <array>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "emulators/bus/spi_stream.hpp"
#include "emulators/bus/targets.hpp"
#include "emulators/nrf24l01/nrf24l01_registers.hpp"

namespace emulators::nrf24l01 {

struct GroundStationPacket {
  bus::TimeUs received_us = 0;
  std::vector<uint8_t> payload;
};

struct GroundStation {
  uint8_t channel = 76;
  std::array<uint8_t, 5> address{{0xE7, 0xE7, 0xE7, 0xE7, 0xE7}};
  bool two_mbps = false;
  bool in_range = true;
  double loss_probability = 0.0;  // per attempt, 0..1
};

struct Faults {
  bool disconnected = false;
  bool dead_chip = false;
  bool stuck = false;
};

// What the air between the radio and the station does to one attempt: true
// when the station receives the packet intact.
class AirPath {
 public:
  virtual ~AirPath() = default;
  virtual bool carries(bus::TimeUs start_us, bus::TimeUs end_us, const std::vector<uint8_t>& payload) = 0;
};

class Nrf24l01Emulator final : public bus::SpiStreamTarget {
 public:
  static constexpr size_t kPayloadMax = 32;
  static constexpr size_t kFifoDepth = 3;

  explicit Nrf24l01Emulator(uint64_t seed);

  // --- physical face ---
  // Runs the radio up to now with the old station, then switches: attempts
  // that finished before now were heard (or not) by the station as it was.
  void set_station(bus::TimeUs now_us, const GroundStation& station) {
    advance_to(now_us);
    station_ = station;
  }
  const GroundStation& station() const { return station_; }
  const std::vector<GroundStationPacket>& received() const { return received_; }
  Faults& faults() { return faults_; }
  // Every attempt in range, on the station's channel, address and rate goes
  // through `air` (not owned; nullptr: a clean channel).
  void set_air_path(AirPath* air) { air_ = air; }
  // Runs the radio up to now (transfer() and set_input_pin() do this too).
  void advance_to(bus::TimeUs now_us);
  uint8_t register_value(Reg r) const { return regs_[static_cast<uint8_t>(r)]; }
  std::array<uint8_t, 5> tx_address() const { return tx_addr_; }
  uint32_t attempts() const { return attempts_; }

  // --- wire face ---
  bus::Reply transfer(bus::TimeUs now_us, const uint8_t* tx, uint8_t* rx, size_t n) override;
  void set_input_pin(uint8_t pin, bool high, bus::TimeUs now_us) override;
  bool output_pin(uint8_t pin) const override;
  void select(bus::TimeUs now_us) override;
  uint8_t exchange(uint8_t mosi, bus::TimeUs now_us) override;
  void deselect(bus::TimeUs now_us) override;
  bool output_pin_at(uint8_t pin, bus::TimeUs now_us) override {
    advance_to(now_us);
    return output_pin(pin);
  }

 private:
  void reset();
  uint8_t status() const;
  uint8_t fifo_status() const;
  void write_register(uint8_t reg, const uint8_t* data, size_t n);
  void read_register(uint8_t reg, uint8_t* out, size_t n) const;
  bool transmitting_allowed() const;
  void maybe_start(bus::TimeUs now_us);
  uint64_t air_time_us() const;
  bool station_hears();

  std::array<uint8_t, 0x18> regs_{};
  std::array<uint8_t, 5> rx_addr_p0_{}, rx_addr_p1_{}, tx_addr_{};
  std::deque<std::vector<uint8_t>> tx_fifo_;
  bool ce_ = false;
  bool busy_ = false;
  bus::TimeUs attempt_done_us_ = 0;
  uint8_t retries_left_ = 0;
  bus::TimeUs now_us_ = 0;
  uint32_t attempts_ = 0;
  bool pending_delivered_ = false;  // the FIFO head already reached the station

  // The transaction between select() and deselect().
  bool selected_ = false;
  bool select_faulted_ = false;  // disconnected or dead at the falling edge: it changes nothing
  size_t position_ = 0;          // bytes exchanged so far
  uint8_t latched_status_ = 0;
  uint8_t command_ = 0;
  std::array<uint8_t, kPayloadMax> read_data_{};  // a read command's answer, byte 1 on
  std::vector<uint8_t> write_data_;               // bytes after the command, at most kPayloadMax

  GroundStation station_{};
  Faults faults_{};
  AirPath* air_ = nullptr;
  std::vector<GroundStationPacket> received_;
  std::mt19937_64 rng_;
};

}  // namespace emulators::nrf24l01
