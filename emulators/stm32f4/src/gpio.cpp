#include "emulators/stm32f4/gpio.hpp"

namespace emulators::stm32f4 {

namespace {
// Reset values differ for ports A and B (debug pins, RM0090 8.4).
uint32_t moder_reset(int port) { return port == 0 ? 0xA8000000u : port == 1 ? 0x00000280u : 0u; }
uint32_t ospeedr_reset(int port) { return port == 1 ? 0x000000C0u : 0u; }
uint32_t pupdr_reset(int port) { return port == 0 ? 0x64000000u : port == 1 ? 0x00000100u : 0u; }
constexpr uint32_t kAll = 0xFFFFFFFFu;
}  // namespace

GpioPort::GpioPort(int port, const SimClock& clock, const Rcc& rcc)
    : port_(port),
      name_(std::string("GPIO") + static_cast<char>('A' + port)),
      clock_(clock),
      rcc_(rcc),
      regs_({
          {gpio::MODER, "GPIOx_MODER", moder_reset(port), kAll, kAll},
          {gpio::OTYPER, "GPIOx_OTYPER", 0, 0xFFFFu, 0xFFFFu},
          {gpio::OSPEEDR, "GPIOx_OSPEEDR", ospeedr_reset(port), kAll, kAll},
          {gpio::PUPDR, "GPIOx_PUPDR", pupdr_reset(port), kAll, kAll},
          {gpio::ODR, "GPIOx_ODR", 0, 0xFFFFu, 0xFFFFu},
          {gpio::AFRL, "GPIOx_AFRL", 0, kAll, kAll},
          {gpio::AFRH, "GPIOx_AFRH", 0, kAll, kAll},
      }) {}

void GpioPort::reset() {
  regs_.reset();
  driven_mask_ = driven_levels_ = 0;
}

uint16_t GpioPort::output_mask() const {
  const uint32_t moder = regs_.at(gpio::MODER);
  uint16_t out = 0;
  for (int p = 0; p < 16; ++p)
    if (((moder >> (2 * p)) & 3u) == 1u) out |= static_cast<uint16_t>(1u << p);
  return out;
}

void GpioPort::sample_input(int pin, std::function<bool(uint64_t)> level) {
  sampled_.at(static_cast<size_t>(pin)) = std::move(level);
}

uint16_t GpioPort::output_levels() const {
  const uint32_t moder = regs_.at(gpio::MODER);
  const uint32_t odr = regs_.at(gpio::ODR);
  uint16_t out = 0;
  for (int p = 0; p < 16; ++p) {
    if (((moder >> (2 * p)) & 3u) == 1u && (odr & (1u << p))) out |= static_cast<uint16_t>(1u << p);
  }
  return out;
}

uint32_t GpioPort::idr() const {
  const uint32_t moder = regs_.at(gpio::MODER);
  const uint32_t pupdr = regs_.at(gpio::PUPDR);
  const uint32_t odr = regs_.at(gpio::ODR);
  uint32_t v = 0;
  for (int p = 0; p < 16; ++p) {
    const uint32_t bitp = 1u << p;
    bool level;
    if (((moder >> (2 * p)) & 3u) == 1u) {
      level = (odr & bitp) != 0;
    } else if (sampled_[static_cast<size_t>(p)]) {
      level = sampled_[static_cast<size_t>(p)](clock_.now_ps());
    } else if (driven_mask_ & bitp) {
      level = (driven_levels_ & bitp) != 0;
    } else {
      level = ((pupdr >> (2 * p)) & 3u) == 1u;  // pull-up reads 1; pull-down and floating read 0
    }
    if (level) v |= bitp;
  }
  return v;
}

void GpioPort::set_odr(uint32_t odr) {
  const uint16_t before = output_levels();
  const uint32_t odr_before = regs_.at(gpio::ODR);
  regs_.at(gpio::ODR) = odr & 0xFFFFu;
  const uint16_t after = output_levels();
  if (before != after && on_edge_) {
    for (int p = 0; p < 16; ++p) {
      if (((before ^ after) >> p) & 1u) on_edge_({port_, p, ((after >> p) & 1u) != 0, clock_.now_ps()});
    }
  }
  if (odr_before != regs_.at(gpio::ODR))
    for (const auto& cb : on_pins_changed_) cb(clock_.now_ps());
}

void GpioPort::set_moder(uint32_t moder) {
  const uint16_t before = output_levels();
  const uint16_t mask_before = output_mask();
  regs_.at(gpio::MODER) = moder;
  const uint16_t after = output_levels();
  if (before != after && on_edge_) {
    for (int p = 0; p < 16; ++p) {
      if (((before ^ after) >> p) & 1u) on_edge_({port_, p, ((after >> p) & 1u) != 0, clock_.now_ps()});
    }
  }
  if (mask_before != output_mask())
    for (const auto& cb : on_pins_changed_) cb(clock_.now_ps());
}

void GpioPort::drive_input(int pin, bool level) {
  driven_mask_ = static_cast<uint16_t>(driven_mask_ | (1u << pin));
  driven_levels_ = static_cast<uint16_t>(level ? (driven_levels_ | (1u << pin)) : (driven_levels_ & ~(1u << pin)));
}

void GpioPort::release_input(int pin) { driven_mask_ = static_cast<uint16_t>(driven_mask_ & ~(1u << pin)); }

bool GpioPort::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::ahb1, 1u << port_)) {
    why = name_ + " read with its clock off (RCC_AHB1ENR bit " + std::to_string(port_) + " = 0): reads 0";
    value = 0;
    return true;
  }
  const uint32_t word = offset & ~3u;
  uint32_t w;
  if (word == gpio::IDR) {
    w = idr();
  } else if (word == gpio::BSRR) {
    w = 0;  // write-only, reads 0
  } else if (word == gpio::LCKR) {
    why = "GPIOx_LCKR (the lock sequence) is not modelled";
    return false;
  } else {
    if (!bank_read(regs_, word, 4, w, why)) return false;
  }
  if (size == 4 && offset == word) {
    value = w;
  } else if ((size == 2 && (offset & 1u) == 0) || size == 1) {
    value = (w >> (8 * (offset & 3u))) & ((1u << (8 * size)) - 1u);
  } else {
    why = bad_size("GPIO register", size);
    return false;
  }
  return true;
}

bool GpioPort::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (!rcc_.clock_enabled(rcc::Bus::ahb1, 1u << port_)) {
    why = name_ + " written with its clock off (RCC_AHB1ENR bit " + std::to_string(port_) + " = 0): write dropped";
    return true;
  }
  const uint32_t word = offset & ~3u;
  if (word == gpio::BSRR) {
    // BSRR halves may be written alone (BSRRL / BSRRH in ST's older headers).
    uint32_t v = value;
    if (size == 2 && offset == gpio::BSRR + 2) v = value << 16;
    else if (size != 4 && !(size == 2 && offset == gpio::BSRR)) { why = bad_size("GPIOx_BSRR", size); return false; }
    const uint32_t set = v & 0xFFFFu;
    const uint32_t clear = (v >> 16) & ~set;  // set wins when both bits are written
    set_odr((regs_.at(gpio::ODR) & ~clear) | set);
    return true;
  }
  if (word == gpio::IDR) { why = "GPIOx_IDR is read-only"; return false; }
  if (word == gpio::LCKR) { why = "GPIOx_LCKR (the lock sequence) is not modelled"; return false; }
  if (size != 4 || offset != word) { why = bad_size("GPIO register", size); return false; }
  if (word == gpio::ODR) { set_odr(value); return true; }
  if (word == gpio::MODER) { set_moder(value); return true; }
  return bank_write(regs_, word, size, value, why);
}

}  // namespace emulators::stm32f4
