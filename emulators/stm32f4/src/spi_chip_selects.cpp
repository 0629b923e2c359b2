#include "emulators/stm32f4/spi_chip_selects.hpp"

#include <algorithm>
#include <stdexcept>

namespace emulators::stm32f4 {

namespace {

bool driven_low(const GpioPort& port, int pin) {
  const uint16_t bit = static_cast<uint16_t>(1u << pin);
  return (port.output_mask() & bit) != 0 && (port.odr() & bit) == 0;
}

std::string pin_name(const GpioPort& port, int pin) {
  return std::string("P") + static_cast<char>('A' + port.port()) + std::to_string(pin);
}

}  // namespace

SpiChipSelects::SpiChipSelects(Spi& spi) : spi_(spi) {
  spi_.attach([this](uint16_t mosi, uint64_t end_ps) { return exchange(mosi, end_ps); });
}

void SpiChipSelects::attach(GpioPort& port, int pin, SpiDevice* device, std::string name, uint64_t now_ps) {
  if (pin < 0 || pin > 15)
    throw std::invalid_argument("SPI" + std::to_string(spi_.number()) + " chip select: no pin " + std::to_string(pin));
  for (const Select& s : selects_)
    if (s.port == &port && s.pin == pin)
      throw std::invalid_argument("SPI" + std::to_string(spi_.number()) + ": chip select " + pin_name(port, pin) +
                                  " attached twice");
  const bool low = driven_low(port, pin);
  selects_.push_back(Select{&port, pin, device, pin_name(port, pin) + " (" + name + ")", low});
  if (low && device != nullptr) {
    device->select(now_ps);  // already low when wired: a transaction from now
    ++transactions_;
  }
  if (std::find(watched_.begin(), watched_.end(), &port) == watched_.end()) {
    watched_.push_back(&port);
    port.on_pins_changed([this, &port](uint64_t t_ps) { pins_changed(port, t_ps); });
  }
}

bool SpiChipSelects::selected(int port, int pin) const {
  for (const Select& s : selects_)
    if (s.port->port() == port && s.pin == pin) return s.low;
  return false;
}

uint64_t SpiChipSelects::words_unserved() const {
  uint64_t n = 0;
  for (const SpiNote& s : notes_) n += s.count;
  return n;
}

void SpiChipSelects::pins_changed(GpioPort& port, uint64_t t_ps) {
  // Words that ended before this write were clocked with the old levels.
  spi_.advance();
  for (Select& s : selects_) {
    if (s.port != &port) continue;
    const bool low = driven_low(port, s.pin);
    if (low == s.low) continue;
    s.low = low;
    if (s.device == nullptr) continue;
    if (low) {
      s.device->select(t_ps);
      ++transactions_;
    } else {
      s.device->deselect(t_ps);
    }
  }
}

uint16_t SpiChipSelects::exchange(uint16_t mosi, uint64_t end_ps) {
  const SpiFormat format = spi_.format();
  const uint16_t ones = format.bits == 16 ? 0xFFFFu : 0x00FFu;
  const Select* chosen = nullptr;
  int low = 0;
  for (const Select& s : selects_)
    if (s.low) {
      ++low;
      chosen = &s;
    }
  if (low == 1 && chosen->device != nullptr) {
    uint16_t miso = ones;
    std::string why;
    if (chosen->device->exchange(mosi, format, end_ps, miso, why)) {
      ++words_served_;
      return static_cast<uint16_t>(miso & ones);
    }
    note(spi_name() + ": a word to " + chosen->name + " refused: " + why + "; MISO reads all ones", end_ps);
    return ones;
  }
  if (low == 0) {
    note(spi_name() + ": a word clocked with no chip select low: MISO reads all ones", end_ps);
  } else if (low > 1) {
    std::string names;
    for (const Select& s : selects_)
      if (s.low) names += (names.empty() ? "" : " and ") + s.name;
    note(spi_name() + ": a word clocked with chip selects " + names +
             " low at once (contention is not modelled): no device takes it, MISO reads all ones",
         end_ps);
  } else {
    note(spi_name() + ": a word clocked with chip select " + chosen->name +
             " low: no device is modelled behind it, MISO reads all ones",
         end_ps);
  }
  return ones;
}

std::string SpiChipSelects::spi_name() const { return "SPI" + std::to_string(spi_.number()); }

void SpiChipSelects::note(const std::string& text, uint64_t t_ps) {
  for (SpiNote& n : notes_)
    if (n.text == text) {
      ++n.count;
      return;
    }
  notes_.push_back(SpiNote{text, t_ps, 1});
}

}  // namespace emulators::stm32f4
