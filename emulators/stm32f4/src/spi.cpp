#include "emulators/stm32f4/spi.hpp"

#include <algorithm>
#include <stdexcept>

namespace emulators::stm32f4 {

namespace {
using namespace spi;
const SpiInstance kInstances[3] = {
    {1, 0x40013000u, rcc::Bus::apb2, 1u << 12, 35},
    {2, 0x40003800u, rcc::Bus::apb1, 1u << 14, 36},
    {3, 0x40003C00u, rcc::Bus::apb1, 1u << 15, 51},
};
constexpr uint32_t CPHA = 1u << 0, CPOL = 1u << 1, MSTR = 1u << 2, BR = 7u << 3, SPE = 1u << 6,
                   LSBFIRST = 1u << 7, SSI = 1u << 8, SSM = 1u << 9, DFF = 1u << 11;
constexpr uint32_t kCr1Modelled = CPHA | CPOL | MSTR | BR | SPE | LSBFIRST | SSI | SSM | DFF;
constexpr uint32_t kCr2RxneIe = 1u << 6, kCr2TxeIe = 1u << 7, kCr2Ssoe = 1u << 2;
constexpr uint32_t kCr2Modelled = kCr2RxneIe | kCr2TxeIe | kCr2Ssoe;
}  // namespace

const SpiInstance& spi_instance(int number) {
  if (number < 1 || number > 3) throw std::out_of_range("spi_instance: no SPI" + std::to_string(number));
  return kInstances[number - 1];
}

Spi::Spi(const SpiInstance& where, const SimClock& clock, const Rcc& rcc, Nvic& nvic)
    : where_(where), name_("SPI" + std::to_string(where.number)), clock_(clock), rcc_(rcc), nvic_(nvic) {}

uint32_t Spi::sck_hz() const {
  const uint32_t pclk = where_.bus == rcc::Bus::apb2 ? rcc_.clocks().pclk2 : rcc_.clocks().pclk1;
  return pclk >> (((cr1_ >> 3) & 7u) + 1u);
}

SpiFormat Spi::format() const {
  return SpiFormat{static_cast<uint8_t>((cr1_ & DFF) ? 16 : 8), (cr1_ & CPOL) != 0, (cr1_ & CPHA) != 0,
                   (cr1_ & LSBFIRST) != 0};
}

uint64_t Spi::frame_ps() const {
  const uint64_t bits = (cr1_ & DFF) ? 16 : 8;
  return bits * kPsPerSecond / sck_hz();
}

void Spi::update_irq() {
  const bool line = ((cr2_ & kCr2TxeIe) && !txbuf_full_) || ((cr2_ & kCr2RxneIe) && (sr_ & RXNE));
  nvic_.set_irq_line(where_.irq, line);
}

void Spi::start_shift() {
  if (shifting_ || !txbuf_full_) return;
  shifting_ = true;
  shift_word_ = txbuf_;
  txbuf_full_ = false;
  shift_end_ps_ = clock_.now_ps() + frame_ps();
}

void Spi::advance() {
  const uint64_t now = clock_.now_ps();
  bool changed = false;
  while (shifting_ && shift_end_ps_ <= now) {
    const uint16_t mask = (cr1_ & DFF) ? 0xFFFFu : 0x00FFu;
    const uint16_t miso = far_side_ ? static_cast<uint16_t>(far_side_(shift_word_, shift_end_ps_) & mask) : mask;
    ++words_;
    if (sr_ & RXNE) {
      sr_ |= OVR;  // the new word is lost (RM0090 28.4.8)
      sr_read_since_ovr_ = false;
    } else {
      rxbuf_ = miso;
      sr_ |= RXNE;
    }
    shifting_ = false;
    if (txbuf_full_) {
      shifting_ = true;
      shift_word_ = txbuf_;
      txbuf_full_ = false;
      shift_end_ps_ += frame_ps();
    }
    changed = true;
  }
  if (changed) update_irq();
}

bool Spi::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (offset > I2SPR || (offset & 3u) != 0) {
    why = unmodelled_offset(offset);
    return false;
  }
  if (!rcc_.clock_enabled(where_.bus, where_.enable_bit)) { why = name_ + " read with its RCC clock enable off: reads 0";
    value = 0;
    return true; }
  if (size != 4 && size != 2) { why = bad_size(name_.c_str(), size); return false; }
  advance();
  switch (offset) {
    case CR1: value = cr1_; return true;
    case CR2: value = cr2_; return true;
    case SR:
      value = (sr_ & (RXNE | OVR)) | (txbuf_full_ ? 0u : TXE) | ((shifting_ || txbuf_full_) ? BSY : 0u);
      sr_read_since_ovr_ = true;
      return true;
    case DR:
      value = rxbuf_;
      sr_ &= ~RXNE;
      update_irq();
      return true;
    case CRCPR: value = 7; return true;  // reset value; CRC is not modelled
    default: why = unmodelled_offset(offset) + " (CRC and I2S are not modelled)"; return false;
  }
}

bool Spi::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (offset > I2SPR || (offset & 3u) != 0) {
    why = unmodelled_offset(offset);
    return false;
  }
  if (!rcc_.clock_enabled(where_.bus, where_.enable_bit)) { why = name_ + " written with its RCC clock enable off: write dropped";
    return true; }
  if (size != 4 && size != 2) { why = bad_size(name_.c_str(), size); return false; }
  advance();
  switch (offset) {
    case CR1:
      if (value & ~kCr1Modelled & 0xFFFFu) {
        why = name_ + "_CR1: bits " + hex32(value & ~kCr1Modelled) + " (RXONLY/CRC/BIDI) are not modelled";
        return false;
      }
      if ((value & SPE) && (!(value & MSTR) || !(value & SSM) || !(value & SSI))) {
        why = name_ + "_CR1: only master mode with software slave management (MSTR, SSM, SSI) is modelled";
        return false;
      }
      cr1_ = value & 0xFFFFu;
      break;
    case CR2:
      if (value & ~kCr2Modelled & 0xFFu) {
        why = name_ + "_CR2: bits " + hex32(value & ~kCr2Modelled) + " (DMA/TI frame/error interrupt) are not modelled";
        return false;
      }
      cr2_ = value & 0xFFu;
      break;
    case SR:
      break;  // the flags are read-only (CRCERR is rc_w0 but CRC is not modelled)
    case DR:
      if (!(cr1_ & SPE)) { why = name_ + "_DR written with SPE = 0"; return false; }
      txbuf_ = static_cast<uint16_t>(value & ((cr1_ & DFF) ? 0xFFFFu : 0xFFu));
      txbuf_full_ = true;
      start_shift();
      break;
    case CRCPR:
      if ((value & 0xFFFFu) != 7) { why = name_ + "_CRCPR: CRC is not modelled"; return false; }
      break;
    default: why = unmodelled_offset(offset) + " (CRC and I2S are not modelled)"; return false;
  }
  update_irq();
  return true;
}

}  // namespace emulators::stm32f4
