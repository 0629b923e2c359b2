#include "rig/board/spi_devices.hpp"

#include <stdexcept>

namespace rig::board {

using emulators::stm32f4::kPsPerUs;
using emulators::stm32f4::SpiFormat;
using emulators::stm32f4::SpiNote;

namespace {

std::string describe(const SpiFormat& f) {
  return std::to_string(f.bits) + "-bit, CPOL " + std::to_string(f.cpol ? 1 : 0) + " CPHA " +
         std::to_string(f.cpha ? 1 : 0) + (f.lsb_first ? ", LSB first" : ", MSB first");
}

void check_pin(GpioPinRef p, const char* what) {
  if (p.port < 0 || p.port > 8 || p.pin < 0 || p.pin > 15)
    throw std::invalid_argument(std::string(what) + ": no pin " + std::to_string(p.pin) + " on GPIO port " +
                                std::to_string(p.port) + " of the STM32F407 (ports A..I, pins 0..15)");
}

}  // namespace

// The machine's view of one device: machine times shifted to trial time,
// the frame format checked, and whether a transaction is open (a power loss
// ends it).
class SpiWiring::Device final : public emulators::stm32f4::SpiDevice {
 public:
  Device(const SpiWiring& wiring, emulators::bus::SpiStreamTarget* target, SpiFormat format)
      : wiring_(wiring), target_(target), format_(format) {}
  void select(uint64_t t_ps) override {
    open_ = true;
    target_->select(wiring_.trial_us(t_ps));
  }
  bool exchange(uint16_t mosi, const SpiFormat& f, uint64_t end_ps, uint16_t& miso, std::string& why) override {
    if (f.bits != format_.bits || f.cpol != format_.cpol || f.cpha != format_.cpha || f.lsb_first != format_.lsb_first) {
      why = "the master sends " + describe(f) + " frames, the device takes " + describe(format_);
      return false;
    }
    // Only byte-wide devices are modelled (format_.bits is 8: attach_spi).
    miso = target_->exchange(static_cast<uint8_t>(mosi), wiring_.trial_us(end_ps));
    return true;
  }
  void deselect(uint64_t t_ps) override {
    open_ = false;
    target_->deselect(wiring_.trial_us(t_ps));
  }
  void power_lost(uint64_t trial_ps) {
    if (open_) target_->deselect(trial_ps / kPsPerUs);
    open_ = false;
  }

 private:
  const SpiWiring& wiring_;
  emulators::bus::SpiStreamTarget* target_;
  SpiFormat format_;
  bool open_ = false;
};

SpiWiring::SpiWiring(const uint64_t& origin_ps) : origin_ps_(origin_ps) {}
SpiWiring::~SpiWiring() = default;

uint64_t SpiWiring::trial_us(uint64_t machine_ps) const { return (machine_origin_ps_ + machine_ps) / kPsPerUs; }

void SpiWiring::attach_spi(int spi, GpioPinRef cs, emulators::bus::SpiStreamTarget* device, const std::string& name,
                           SpiFormat format) {
  if (spi < 1 || spi > 3) throw std::invalid_argument("no SPI" + std::to_string(spi) + " on the STM32F407 (1..3)");
  check_pin(cs, ("SPI" + std::to_string(spi) + " chip select of " + name).c_str());
  if (format.bits != 8)
    throw std::invalid_argument("SPI" + std::to_string(spi) + " " + name + ": only byte-wide devices are modelled");
  for (const Attached& a : attached_)
    if (a.cs.port == cs.port && a.cs.pin == cs.pin)
      throw std::invalid_argument("SPI" + std::to_string(spi) + " " + name + ": its chip select is already " + a.name +
                                  "'s");
  attached_.push_back(Attached{spi, cs, device != nullptr ? std::make_unique<Device>(*this, device, format) : nullptr,
                               name});
  if (machine_ != nullptr) wire_spi(attached_.back());
}

void SpiWiring::wire_output(GpioPinRef pin, emulators::bus::SpiTarget* device, uint8_t device_pin) {
  check_pin(pin, "device input pin");
  if (device == nullptr) throw std::invalid_argument("wire_output: no device");
  outputs_.push_back(std::make_unique<OutputLink>(OutputLink{pin, device, device_pin}));
  if (machine_ != nullptr) wire_output_pin(*outputs_.back());
}

void SpiWiring::wire_input(GpioPinRef pin, emulators::bus::SpiStreamTarget* device, uint8_t device_pin) {
  check_pin(pin, "device output pin");
  if (device == nullptr) throw std::invalid_argument("wire_input: no device");
  inputs_.push_back(InputLink{pin, device, device_pin});
  if (machine_ != nullptr) wire_input_pin(inputs_.back());
}

void SpiWiring::wire_spi(const Attached& a) {
  auto& bus = buses_[static_cast<size_t>(a.spi - 1)];
  if (!bus) bus = std::make_unique<emulators::stm32f4::SpiChipSelects>(machine_->spi(a.spi));
  bus->attach(machine_->gpio(a.cs.port), a.cs.pin, a.device.get(), a.name, machine_->now_ps());
}

void SpiWiring::wire_output_pin(OutputLink& link) {
  emulators::stm32f4::GpioPort& port = machine_->gpio(link.pin.port);
  port.on_pins_changed([this, &link, &port](uint64_t t_ps) {
    const uint16_t bit = static_cast<uint16_t>(1u << link.pin.pin);
    const bool level = (port.output_mask() & port.odr() & bit) != 0;
    if (level == link.level) return;
    link.level = level;
    link.device->set_input_pin(link.device_pin, level, trial_us(t_ps));
  });
}

void SpiWiring::wire_input_pin(const InputLink& link) {
  machine_->gpio(link.pin.port).sample_input(link.pin.pin, [this, link](uint64_t now_ps) {
    return link.device->output_pin_at(link.device_pin, trial_us(now_ps));
  });
}

void SpiWiring::connect(emulators::stm32f4::Machine& machine) {
  harvest();
  machine_ = &machine;
  machine_origin_ps_ = origin_ps_;
  for (const Attached& a : attached_) wire_spi(a);
  for (auto& o : outputs_) wire_output_pin(*o);
  for (const InputLink& i : inputs_) wire_input_pin(i);
}

void SpiWiring::power_lost(uint64_t trial_ps) {
  for (Attached& a : attached_)
    if (a.device) a.device->power_lost(trial_ps);
  for (auto& o : outputs_) {
    if (o->level) o->device->set_input_pin(o->device_pin, false, trial_ps / kPsPerUs);
    o->level = false;
  }
  // The machine stays as it is (its callbacks still hold the chip selects)
  // until the next connect() replaces it.
}

void SpiWiring::harvest() {
  for (auto& bus : buses_) {
    if (!bus) continue;
    for (const SpiNote& n : bus->notes()) {
      const uint64_t first_ps = machine_origin_ps_ + n.first_ps;
      bool merged = false;
      for (SpiNote& p : past_notes_)
        if (p.text == n.text) {
          p.count += n.count;
          merged = true;
        }
      if (!merged) past_notes_.push_back(SpiNote{n.text, first_ps, n.count});
    }
    past_transactions_ += bus->transactions();
    past_served_ += bus->words_served();
    bus.reset();
  }
}

std::vector<SpiNote> SpiWiring::notes() const {
  std::vector<SpiNote> all = past_notes_;
  for (const auto& bus : buses_) {
    if (!bus) continue;
    for (const SpiNote& n : bus->notes()) {
      bool merged = false;
      for (SpiNote& p : all)
        if (p.text == n.text) {
          p.count += n.count;
          merged = true;
        }
      if (!merged) all.push_back(SpiNote{n.text, machine_origin_ps_ + n.first_ps, n.count});
    }
  }
  return all;
}

uint64_t SpiWiring::transactions() const {
  uint64_t n = past_transactions_;
  for (const auto& bus : buses_)
    if (bus) n += bus->transactions();
  return n;
}

uint64_t SpiWiring::words_served() const {
  uint64_t n = past_served_;
  for (const auto& bus : buses_)
    if (bus) n += bus->words_served();
  return n;
}

uint64_t SpiWiring::words_unserved() const {
  uint64_t n = 0;
  for (const SpiNote& s : notes()) n += s.count;
  return n;
}

}  // namespace rig::board
