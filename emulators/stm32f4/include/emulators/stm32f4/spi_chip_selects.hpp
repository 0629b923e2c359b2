#pragma once
// An SPI master's far side as a board wires it: devices behind chip selects
// that are GPIO outputs, active low (RM0090 28.3.1: with software slave
// management the peripheral drives no NSS; the firmware frames each
// transaction with a GPIO). The Spi model stays word-level and keeps the
// timing (a word's last bit at PCLK / 2^(BR+1)); this class decides who
// takes each word:
//
//   - a chip select is low when its pin is a general-purpose output driving
//     0; a pin not (yet) configured as an output selects nothing;
//   - its falling edge calls SpiDevice::select, its rising edge deselect,
//     at the time of the GPIO write; words whose last bit ended before the
//     edge are delivered first (Spi::advance), so a transaction holds
//     exactly the words clocked while its chip select was low;
//   - a word goes to the one device whose chip select is low when its last
//     bit ends.
//
// Nothing silent: a word clocked with no chip select low, with two low at
// once (contention is not modelled), with a chip select low that has no
// device modelled behind it, or refused by the device (a frame format it
// does not take), reads all ones on MISO (the port's pull-up) and is noted
// with its text, count and first time (notes()).
#include <cstdint>
#include <string>
#include <vector>

#include "emulators/stm32f4/gpio.hpp"
#include "emulators/stm32f4/spi.hpp"

namespace emulators::stm32f4 {

// One device on one chip select, as the wire shows it (times in the
// machine's picoseconds).
class SpiDevice {
 public:
  virtual ~SpiDevice() = default;
  virtual void select(uint64_t t_ps) = 0;
  // One word, its last bit ending at end_ps; false (with why) refuses it.
  virtual bool exchange(uint16_t mosi, const SpiFormat& format, uint64_t end_ps, uint16_t& miso,
                        std::string& why) = 0;
  virtual void deselect(uint64_t t_ps) = 0;
};

struct SpiNote {
  std::string text;
  uint64_t first_ps;
  uint64_t count;
};

class SpiChipSelects {
 public:
  // Takes over `spi`'s far side. Must outlive every run of the machine that
  // holds `spi` and the GPIO ports given to attach() (their callbacks hold it).
  explicit SpiChipSelects(Spi& spi);
  SpiChipSelects(const SpiChipSelects&) = delete;
  SpiChipSelects& operator=(const SpiChipSelects&) = delete;

  // `device` behind the chip select on `port` pin `pin`, named `name` in
  // notes; nullptr declares a chip select with nothing modelled behind it.
  // now_ps: the machine's time (a pin already driven low selects the device
  // from then). Throws std::invalid_argument for a pin attached twice or out
  // of range.
  void attach(GpioPort& port, int pin, SpiDevice* device, std::string name, uint64_t now_ps);

  const std::vector<SpiNote>& notes() const { return notes_; }
  uint64_t words_unserved() const;           // the notes' words
  uint64_t words_served() const { return words_served_; }
  uint64_t transactions() const { return transactions_; }  // falling edges with a device behind
  // Whether the chip select on (port, pin) is low now.
  bool selected(int port, int pin) const;

 private:
  struct Select {
    GpioPort* port;
    int pin;
    SpiDevice* device;
    std::string name;  // e.g. "PE7 (nRF24L01)"
    bool low;
  };
  void pins_changed(GpioPort& port, uint64_t t_ps);
  uint16_t exchange(uint16_t mosi, uint64_t end_ps);
  void note(const std::string& text, uint64_t t_ps);
  std::string spi_name() const;

  Spi& spi_;
  std::vector<Select> selects_;
  std::vector<GpioPort*> watched_;
  std::vector<SpiNote> notes_;
  uint64_t words_served_ = 0;
  uint64_t transactions_ = 0;
};

}  // namespace emulators::stm32f4
