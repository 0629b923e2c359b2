#pragma once
// The rig's SPI device emulators (emulators::bus::SpiStreamTarget: chip
// select, bytes, chip select) and the device pins beside them on a board
// image's SPI masters and GPIO, in trial time, across the board's power
// cycles (BoardEndpoint connects a freshly powered machine each time).
//
//   attach_spi   a device behind a chip select (a GPIO output, active low) on
//                SPI1..3, through emulators::stm32f4::SpiChipSelects: its
//                falling edge is the device's select(), each word clocked
//                while it is low an exchange(), its rising edge deselect(),
//                at the times the SPI and GPIO models give (the last bit of
//                a word; the GPIO write), shifted by the power-on time and
//                rounded down to the microsecond. A word in another format
//                than the device's (size, CPOL/CPHA, bit order) is refused
//                and noted. A nullptr device declares a chip select the
//                board wires to nothing modelled (words there are noted).
//   wire_output  an output pin of the image to a device's input pin (the
//                nRF24L01's CE): the level the port drives, low while the pin
//                is not an output.
//   wire_input   a device's output pin to an input pin of the image (the
//                nRF24L01's IRQ): sampled at each read of the port's IDR, the
//                device run up to that time.
//
// A power loss ends an open transaction as the released chip select ends
// it (deselect at the time of the loss) and takes the driven device inputs
// low; the devices keep their state (they are not reset with the MCU).
// Every word nobody took is noted (notes(): text, count, first trial time),
// from every power-up of the board.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "emulators/bus/spi_stream.hpp"
#include "emulators/stm32f4/machine.hpp"
#include "emulators/stm32f4/spi_chip_selects.hpp"

namespace rig::board {

struct GpioPinRef {
  int port;  // 0 = A .. 8 = I
  int pin;   // 0..15
};

class SpiWiring {
 public:
  // origin_ps: the trial time of the board's power-on (its machine's time 0).
  explicit SpiWiring(const uint64_t& origin_ps);
  ~SpiWiring();
  SpiWiring(const SpiWiring&) = delete;  // the machine's callbacks hold its parts
  SpiWiring& operator=(const SpiWiring&) = delete;

  // Each takes effect in the machine connected now and in every one after.
  // Throws std::invalid_argument for a bus or pin that does not exist or a
  // chip select given twice.
  void attach_spi(int spi, GpioPinRef cs, emulators::bus::SpiStreamTarget* device, const std::string& name,
                  emulators::stm32f4::SpiFormat format = {});
  void wire_output(GpioPinRef pin, emulators::bus::SpiTarget* device, uint8_t device_pin);
  void wire_input(GpioPinRef pin, emulators::bus::SpiStreamTarget* device, uint8_t device_pin);

  // A freshly powered machine (the previous one's links are dropped).
  void connect(emulators::stm32f4::Machine& machine);
  // The board's power is removed at trial time trial_ps.
  void power_lost(uint64_t trial_ps);

  // first_ps in trial time.
  std::vector<emulators::stm32f4::SpiNote> notes() const;
  uint64_t transactions() const;
  uint64_t words_served() const;
  uint64_t words_unserved() const;

 private:
  class Device;
  struct OutputLink {
    GpioPinRef pin;
    emulators::bus::SpiTarget* device;
    uint8_t device_pin;
    bool level = false;  // as the device was last told
  };
  struct InputLink {
    GpioPinRef pin;
    emulators::bus::SpiStreamTarget* device;
    uint8_t device_pin;
  };
  struct Attached {
    int spi;
    GpioPinRef cs;
    std::unique_ptr<Device> device;  // nullptr: nothing modelled
    std::string name;
  };

  uint64_t trial_us(uint64_t machine_ps) const;
  void wire_spi(const Attached& a);
  void wire_output_pin(OutputLink& link);
  void wire_input_pin(const InputLink& link);
  void harvest();  // the last machine's chip-select notes and counts into the totals

  const uint64_t& origin_ps_;
  emulators::stm32f4::Machine* machine_ = nullptr;
  uint64_t machine_origin_ps_ = 0;  // origin_ps_ when machine_ was connected
  std::vector<Attached> attached_;
  std::vector<std::unique_ptr<OutputLink>> outputs_;
  std::vector<InputLink> inputs_;
  std::array<std::unique_ptr<emulators::stm32f4::SpiChipSelects>, 3> buses_;  // of the present machine
  std::vector<emulators::stm32f4::SpiNote> past_notes_;  // trial times
  uint64_t past_transactions_ = 0, past_served_ = 0;
};

}  // namespace rig::board
