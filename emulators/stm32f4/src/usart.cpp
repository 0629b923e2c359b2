#include "emulators/stm32f4/usart.hpp"

#include <algorithm>
#include <stdexcept>

namespace emulators::stm32f4 {

namespace {
using namespace usart;

// RM0090 table 1 (bases), 7.3.13/7.3.14 (enables), table 61 (IRQs).
const UsartInstance kInstances[6] = {
    {1, 0x40011000u, rcc::Bus::apb2, 1u << 4, 37},  {2, 0x40004400u, rcc::Bus::apb1, 1u << 17, 38},
    {3, 0x40004800u, rcc::Bus::apb1, 1u << 18, 39}, {4, 0x40004C00u, rcc::Bus::apb1, 1u << 19, 52},
    {5, 0x40005000u, rcc::Bus::apb1, 1u << 20, 53}, {6, 0x40011400u, rcc::Bus::apb2, 1u << 5, 71},
};

constexpr uint32_t kCr1Modelled = CR1_RE | CR1_TE | CR1_RXNEIE | CR1_TCIE | CR1_TXEIE | (1u << 8) /*PEIE*/ |
                                  CR1_M | CR1_UE | CR1_OVER8;
constexpr uint32_t kCr2StopMask = 3u << 12;
constexpr uint32_t kCr2Modelled = kCr2StopMask | 0xFu /*ADD*/;
constexpr uint32_t kCr3Modelled = CR3_EIE | (1u << 11) /*ONEBIT*/;
}  // namespace

const UsartInstance& usart_instance(int number) {
  if (number < 1 || number > 6) throw std::out_of_range("usart_instance: no USART" + std::to_string(number));
  return kInstances[number - 1];
}

Usart::Usart(const UsartInstance& where, const SimClock& clock, const Rcc& rcc, Nvic& nvic)
    : where_(where),
      name_((where.number == 4 || where.number == 5 ? "UART" : "USART") + std::to_string(where.number)),
      clock_(clock),
      rcc_(rcc),
      nvic_(nvic) {}

void Usart::reset() {
  sr_ = TXE | TC;
  brr_ = cr1_ = cr2_ = cr3_ = gtpr_ = 0;
  tdr_full_ = shifting_ = false;
  rx_line_.clear();
  rx_next_end_ps_ = kNever;
  stats_ = {};
  update_irq();
}

uint32_t Usart::kernel_hz() const {
  return where_.bus == rcc::Bus::apb2 ? rcc_.clocks().pclk2 : rcc_.clocks().pclk1;
}

// Clocks of the kernel clock per bit: 16 x USARTDIV (OVER8 = 0) is BRR
// itself; 8 x USARTDIV (OVER8 = 1) is 8 x mantissa + fraction[2:0].
static uint32_t clocks_per_bit(uint32_t brr, bool over8) {
  return over8 ? 8u * (brr >> 4) + (brr & 7u) : brr & 0xFFFFu;
}

uint32_t Usart::baud() const {
  const uint32_t cpb = clocks_per_bit(brr_, (cr1_ & CR1_OVER8) != 0);
  return cpb == 0 ? 0 : kernel_hz() / cpb;
}

uint64_t Usart::frame_ps() const {
  const uint32_t cpb = clocks_per_bit(brr_, (cr1_ & CR1_OVER8) != 0);
  if (cpb == 0 || kernel_hz() == 0) return 0;
  static constexpr uint32_t kStopHalfBits[4] = {2, 1, 4, 3};  // 1, 0.5, 2, 1.5 stop bits
  const uint32_t half_bits = 2u * (1u + ((cr1_ & CR1_M) ? 9u : 8u)) + kStopHalfBits[(cr2_ >> 12) & 3u];
  const WideUint num = static_cast<WideUint>(half_bits) * cpb * kPsPerSecond;
  return static_cast<uint64_t>(num / (2u * static_cast<uint64_t>(kernel_hz())));
}

void Usart::update_irq() {
  const bool line = ((cr1_ & CR1_TXEIE) && !tdr_full_) || ((cr1_ & CR1_TCIE) && (sr_ & TC)) ||
                    ((cr1_ & CR1_RXNEIE) && (sr_ & (RXNE | ORE)));
  nvic_.set_irq_line(where_.irq, line);
}

void Usart::start_shift() {
  if (shifting_ || !tdr_full_ || !(cr1_ & CR1_UE) || !(cr1_ & CR1_TE)) return;
  shifting_ = true;
  shift_byte_ = tdr_;
  tdr_full_ = false;
  shift_end_ps_ = std::max(shift_end_ps_, clock_.now_ps()) + frame_ps();
}

void Usart::advance() {
  const uint64_t now = clock_.now_ps();
  bool changed = false;
  while (shifting_ && shift_end_ps_ <= now) {
    shifting_ = false;
    ++stats_.tx_bytes;
    if (on_tx_) on_tx_({shift_byte_, shift_end_ps_});
    changed = true;
    if (tdr_full_ && (cr1_ & CR1_TE) && (cr1_ & CR1_UE)) {
      shifting_ = true;  // the next frame starts as this one's stop bit ends
      shift_byte_ = tdr_;
      tdr_full_ = false;
      shift_end_ps_ += frame_ps();
    } else {
      sr_ |= TC;
    }
  }
  while (!rx_line_.empty() && rx_next_end_ps_ <= now) {
    const LineByte b = rx_line_.front();
    rx_line_.pop_front();
    if (!(cr1_ & CR1_UE) || !(cr1_ & CR1_RE)) {
      ++stats_.rx_dropped;
    } else if (sr_ & RXNE) {
      sr_ |= ORE;
      sr_read_since_ore_ = false;
      ++stats_.rx_overruns;
    } else {
      rdr_ = b.value;
      sr_ = (sr_ & ~(PE | FE | NF)) | b.sr_errors | RXNE;
      ++stats_.rx_bytes;
    }
    rx_next_end_ps_ = rx_line_.empty() ? kNever : rx_next_end_ps_ + frame_ps();
    changed = true;
  }
  if (changed) update_irq();
}

uint64_t Usart::next_event_ps() const {
  return std::min(shifting_ ? shift_end_ps_ : kNever, rx_line_.empty() ? kNever : rx_next_end_ps_);
}

void Usart::receive(const uint8_t* bytes, size_t n, uint32_t sr_errors) {
  const uint64_t frame = frame_ps();
  for (size_t i = 0; i < n; ++i) {
    if (frame == 0) {  // no baud rate: nothing can be sampled
      ++stats_.rx_dropped;
      continue;
    }
    if (rx_line_.empty()) rx_next_end_ps_ = clock_.now_ps() + frame;
    rx_line_.push_back({bytes[i], sr_errors & (PE | FE | NF)});
  }
}

bool Usart::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (offset > GTPR || (offset & 3u) != 0) {
    why = unmodelled_offset(offset);
    return false;
  }
  if (!rcc_.clock_enabled(where_.bus, where_.enable_bit)) {
    why = name_ + " read with its RCC clock enable off: reads 0";
    value = 0;
    return true;
  }
  if (size != 4 && size != 2) {
    why = bad_size(name_.c_str(), size);
    return false;
  }
  advance();
  switch (offset) {
    case SR:
      value = (sr_ & ~TXE) | (tdr_full_ ? 0u : TXE);
      sr_read_since_ore_ = true;
      return true;
    case DR:
      value = rdr_;
      sr_ &= ~RXNE;
      // SR read then DR read clears ORE and the error flags.
      if (sr_read_since_ore_) sr_ &= ~(ORE | PE | FE | NF);
      update_irq();
      return true;
    case BRR: value = brr_; return true;
    case CR1: value = cr1_; return true;
    case CR2: value = cr2_; return true;
    case CR3: value = cr3_; return true;
    case GTPR: value = gtpr_; return true;
    default: why = unmodelled_offset(offset); return false;
  }
}

bool Usart::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (offset > GTPR || (offset & 3u) != 0) {
    why = unmodelled_offset(offset);
    return false;
  }
  if (!rcc_.clock_enabled(where_.bus, where_.enable_bit)) {
    why = name_ + " written with its RCC clock enable off: write dropped";
    return true;
  }
  if (size != 4 && size != 2) {
    why = bad_size(name_.c_str(), size);
    return false;
  }
  advance();
  switch (offset) {
    case SR:
      // TC and RXNE are cleared by writing 0 (rc_w0); the other flags are read-only.
      sr_ &= value | ~(TC | RXNE);
      break;
    case DR:
      if (!(cr1_ & CR1_UE)) {
        why = name_ + "_DR written with UE = 0";
        return false;
      }
      tdr_ = static_cast<uint8_t>(value);
      tdr_full_ = true;
      sr_ &= ~TC;
      start_shift();
      break;
    case BRR: brr_ = value & 0xFFFFu; break;
    case CR1: {
      if (value & ~kCr1Modelled & 0xBFFFu) {
        why = name_ + "_CR1: bits " + hex32(value & ~kCr1Modelled) + " (SBK/RWU/IDLEIE/PS/PCE/WAKE) are not modelled";
        return false;
      }
      const bool te_rising = (value & CR1_TE) && !(cr1_ & CR1_TE) && (value & CR1_UE);
      cr1_ = value & 0xBFFFu;
      if (te_rising && !shifting_) {
        // Setting TE sends an idle frame first (RM0090 30.3.2).
        // A byte written before TE waits for it (start_shift chains after it).
        shift_end_ps_ = clock_.now_ps() + frame_ps();
      }
      start_shift();
      break;
    }
    case CR2:
      if (value & ~kCr2Modelled & 0x7F7Fu) {
        why = name_ + "_CR2: LIN/clock/break bits " + hex32(value) + " are not modelled";
        return false;
      }
      cr2_ = value & 0x7F7Fu;
      break;
    case CR3:
      if (value & ~kCr3Modelled & 0x0FFFu) {
        why = name_ + "_CR3: bits " + hex32(value & ~kCr3Modelled) +
              " (IrDA/half-duplex/smartcard/DMA/flow control) are not modelled";
        return false;
      }
      cr3_ = value & 0x0FFFu;
      break;
    case GTPR:
      if ((value & 0xFFFFu) != 0) {
        why = name_ + "_GTPR: guard time and prescaler (smartcard/IrDA) are not modelled";
        return false;
      }
      gtpr_ = 0;
      break;
    default: why = unmodelled_offset(offset); return false;
  }
  update_irq();
  return true;
}

}  // namespace emulators::stm32f4
