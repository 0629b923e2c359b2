#include "emulators/stm32f4/i2c.hpp"

#include <stdexcept>

namespace emulators::stm32f4 {

namespace {
using namespace i2c;
// RM0090 table 1 (bases), 7.3.13 (enables), table 61 (IRQs).
const I2cInstance kInstances[3] = {
    {1, 0x40005400u, 1u << 21, 31, 32},
    {2, 0x40005800u, 1u << 22, 33, 34},
    {3, 0x40005C00u, 1u << 23, 72, 73},
};
constexpr uint32_t kCr1Modelled = PE | START | STOP | ACK | POS | SWRST;
constexpr uint32_t kCr2Modelled = 0x3Fu | ITERREN | ITEVTEN | ITBUFEN;
constexpr uint32_t kBitsPerByte = 9;  // 8 data bits and the ACK bit
}  // namespace

const I2cInstance& i2c_instance(int number) {
  if (number < 1 || number > 3) throw std::out_of_range("i2c_instance: no I2C" + std::to_string(number));
  return kInstances[number - 1];
}

I2c::I2c(const I2cInstance& where, const SimClock& clock, const Rcc& rcc, Nvic& nvic)
    : where_(where), name_("I2C" + std::to_string(where.number)), clock_(clock), rcc_(rcc), nvic_(nvic) {}

uint64_t I2c::bit_ps() const {
  const uint32_t pclk = rcc_.clocks().pclk1;
  const uint32_t c = ccr_ & 0xFFFu;
  if (c == 0 || pclk == 0) return 0;
  // Standard mode: Thigh = Tlow = CCR x Tpclk. Fast mode: Tlow/Thigh = 2 (DUTY 0) or 16/9 (DUTY 1).
  const uint64_t factor = (ccr_ & (1u << 15)) ? ((ccr_ & (1u << 14)) ? 25u : 3u) : 2u;
  return factor * c * kPsPerSecond / pclk;
}

void I2c::reset_state() {
  phase_ = Phase::idle;
  event_ps_ = kNever;
  sb_ = addr_ = btf_ = rxne_ = af_ = tra_ = busy_ = msl_ = false;
  sr1_read_ = acked_ = dr_full_ = shift_full_ = latched_ack_ = false;
  cr1_ &= ~(START | STOP);
}

uint32_t I2c::sr1() const {
  const bool transmitter = tra_ && (phase_ == Phase::tx_idle || phase_ == Phase::tx_shifting ||
                                    phase_ == Phase::tx_stretched);
  return (sb_ ? SB : 0u) | (addr_ ? ADDR : 0u) | (btf_ ? BTF : 0u) | (rxne_ ? RXNE : 0u) |
         (transmitter && !dr_full_ ? TXE : 0u) | (af_ ? AF : 0u);
}

uint32_t I2c::sr2() const { return (msl_ ? MSL : 0u) | (busy_ ? BUSY : 0u) | (tra_ ? TRA : 0u); }

void I2c::update_irq() {
  const uint32_t s = sr1();
  const bool ev = (cr2_ & ITEVTEN) && ((s & (SB | ADDR | BTF)) || ((cr2_ & ITBUFEN) && (s & (TXE | RXNE))));
  const bool er = (cr2_ & ITERREN) && (s & AF);
  nvic_.set_irq_line(where_.event_irq, ev);
  nvic_.set_irq_line(where_.error_irq, er);
}

void I2c::begin(Phase p, uint64_t duration_ps) {
  phase_ = p;
  event_ps_ = clock_.now_ps() + duration_ps;
}

void I2c::begin_stop() {
  phase_ = Phase::stopping;
  event_ps_ = clock_.now_ps() + bit_ps();
}

void I2c::begin_start() {
  btf_ = false;
  phase_ = Phase::starting;
  event_ps_ = clock_.now_ps() + bit_ps();
}

void I2c::start_rx_byte(uint64_t from_ps) {
  latched_ack_ = (cr1_ & ACK) != 0;
  phase_ = Phase::rx_shifting;
  event_ps_ = from_ps + kBitsPerByte * bit_ps();
}

// A byte (or the address) just ended: a STOP or repeated START asked for
// during it goes on the bus now.
void I2c::after_byte() {
  if (cr1_ & STOP) begin_stop();
  else if (cr1_ & START) begin_start();
}

void I2c::advance() {
  const uint64_t now = clock_.now_ps();
  bool changed = false;
  while (event_ps_ != kNever && event_ps_ <= now) {
    const uint64_t t = event_ps_;
    event_ps_ = kNever;
    changed = true;
    switch (phase_) {
      case Phase::starting:
        sb_ = true;
        msl_ = busy_ = true;
        cr1_ &= ~START;
        phase_ = Phase::sb_wait;
        break;
      case Phase::address: {
        const bool read = (address_byte_ & 1u) != 0;
        acked_ = devices_ != nullptr && devices_->address(static_cast<uint8_t>(address_byte_ >> 1), read, t);
        if (acked_) {
          addr_ = true;
          tra_ = !read;
          phase_ = Phase::addr_wait;  // SCL stretched until ADDR is cleared
        } else {
          af_ = true;
          phase_ = Phase::held;
        }
        if (!acked_) after_byte();
        break;
      }
      case Phase::tx_shifting: {
        acked_ = devices_ != nullptr && devices_->write(shift_, t);
        if (!acked_) {
          af_ = true;
          phase_ = Phase::held;
          after_byte();
          break;
        }
        if (cr1_ & (STOP | START)) {
          after_byte();
        } else if (dr_full_) {
          shift_ = dr_;
          dr_full_ = false;
          phase_ = Phase::tx_shifting;
          event_ps_ = t + kBitsPerByte * bit_ps();
        } else {
          btf_ = true;
          phase_ = Phase::tx_stretched;
        }
        break;
      }
      case Phase::rx_shifting: {
        const uint8_t byte = devices_ != nullptr ? devices_->read(t) : 0xFF;
        const bool ack = (cr1_ & POS) ? latched_ack_ : (cr1_ & ACK) != 0;
        if (devices_ != nullptr) devices_->read_acked(ack, t);
        if (!rxne_) {
          dr_ = byte;
          rxne_ = true;
        } else {
          shift_ = byte;
          shift_full_ = true;
          btf_ = true;
        }
        if (!ack || (cr1_ & (STOP | START))) {
          phase_ = Phase::held;  // the target stops driving after a NACK
          after_byte();
        } else if (shift_full_) {
          phase_ = Phase::rx_stretched;
        } else {
          start_rx_byte(t);
        }
        break;
      }
      case Phase::stopping:
        if (devices_ != nullptr) devices_->stop(t);
        busy_ = msl_ = tra_ = false;
        cr1_ &= ~STOP;
        phase_ = Phase::idle;
        if (cr1_ & START) begin_start();  // START set during the STOP: a new transfer
        break;
      default: break;
    }
  }
  if (changed) update_irq();
}

uint64_t I2c::next_event_ps() const { return event_ps_; }

bool I2c::read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) {
  if (offset > TRISE || (offset & 3u) != 0) {
    why = unmodelled_offset(offset) + " (FLTR exists on STM32F42x/43x only)";
    return false;
  }
  if (!rcc_.clock_enabled(rcc::Bus::apb1, where_.enable_bit)) {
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
    case CR1: value = cr1_; break;
    case CR2: value = cr2_; break;
    case OAR1: value = oar1_; break;
    case OAR2: value = oar2_; break;
    case CCR: value = ccr_; break;
    case TRISE: value = trise_; break;
    case SR1:
      value = sr1();
      sr1_read_ = true;
      return true;
    case SR2:
      value = sr2();
      if (addr_ && sr1_read_) {
        // ADDR cleared: the transfer goes on (RM0090 27.6.7).
        addr_ = false;
        if (tra_) phase_ = Phase::tx_idle;
        else start_rx_byte(clock_.now_ps());  // a STOP set from now on follows this byte
      }
      sr1_read_ = false;
      break;
    case DR:
      value = dr_;
      if (btf_ && sr1_read_) btf_ = false;
      if (shift_full_) {
        dr_ = shift_;  // the waiting byte moves up; RXNE stays set
        shift_full_ = false;
        btf_ = false;
        if (phase_ == Phase::rx_stretched) start_rx_byte(clock_.now_ps());
      } else {
        rxne_ = false;
      }
      sr1_read_ = false;
      break;
    default: break;
  }
  update_irq();
  return true;
}

bool I2c::write(uint32_t offset, unsigned size, uint32_t value, std::string& why) {
  if (offset > TRISE || (offset & 3u) != 0) {
    why = unmodelled_offset(offset) + " (FLTR exists on STM32F42x/43x only)";
    return false;
  }
  if (!rcc_.clock_enabled(rcc::Bus::apb1, where_.enable_bit)) {
    why = name_ + " written with its RCC clock enable off: write dropped";
    return true;
  }
  if (size != 4 && size != 2) {
    why = bad_size(name_.c_str(), size);
    return false;
  }
  advance();
  switch (offset) {
    case CR1: {
      if (value & ~kCr1Modelled & 0xFFFFu) {
        why = name_ + "_CR1: bits " + hex32(value & ~kCr1Modelled & 0xFFFFu) +
              " (SMBus/PEC/general call/NOSTRETCH/ALERT) are not modelled";
        return false;
      }
      if (value & SWRST) {
        cr1_ = SWRST;
        reset_state();
        break;
      }
      const bool was_enabled = (cr1_ & PE) != 0;
      const uint32_t before = cr1_;
      cr1_ = value & 0xFFFFu;
      if (!(cr1_ & PE)) {
        if (was_enabled) reset_state();
        cr1_ &= ~(START | STOP);
        break;
      }
      if ((cr1_ & START) && !(before & START)) {
        if (bit_ps() == 0) {
          why = name_ + ": START with CCR = 0 (no SCL clock)";
          return false;
        }
        // A START while the clock is stretched or the bus is held is a repeated START.
        if (phase_ == Phase::idle || phase_ == Phase::tx_stretched || phase_ == Phase::held ||
            phase_ == Phase::tx_idle || phase_ == Phase::rx_stretched) {
          begin_start();
        }
      }
      if ((cr1_ & STOP) && !(before & STOP)) {
        if (phase_ == Phase::tx_stretched || phase_ == Phase::held || phase_ == Phase::tx_idle ||
            phase_ == Phase::rx_stretched || phase_ == Phase::addr_wait) {
          begin_stop();
        } else if (phase_ == Phase::idle) {
          cr1_ &= ~STOP;  // nothing to stop
        }
      }
      break;
    }
    case CR2: {
      if (value & ~kCr2Modelled & 0xFFFFu) {
        why = name_ + "_CR2: DMAEN/LAST are not modelled";
        return false;
      }
      const uint32_t freq = value & 0x3Fu;
      if (freq < 2 || freq > 42) {
        why = name_ + "_CR2: FREQ " + std::to_string(freq) + " MHz outside RM0090's 2..42";
        return false;
      }
      cr2_ = value & 0xFFFFu;
      break;
    }
    case OAR1:
      if (value & (1u << 15)) { why = name_ + "_OAR1: 10-bit addressing is not modelled"; return false; }
      oar1_ = value & 0xFFFFu;
      break;
    case OAR2:
      if (value & 1u) { why = name_ + "_OAR2: dual addressing (slave) is not modelled"; return false; }
      oar2_ = value & 0xFFFFu;
      break;
    case CCR: ccr_ = value & 0xCFFFu; break;
    case TRISE: trise_ = value & 0x3Fu; break;
    case SR1:
      if (!(value & AF)) af_ = false;  // error flags: rc_w0
      break;
    case SR2: break;  // read-only
    case DR:
      if (sb_ && sr1_read_) {
        sb_ = false;
        address_byte_ = static_cast<uint8_t>(value);
        begin(Phase::address, kBitsPerByte * bit_ps());
      } else if (phase_ == Phase::tx_idle || phase_ == Phase::tx_stretched) {
        btf_ = false;
        shift_ = static_cast<uint8_t>(value);
        begin(Phase::tx_shifting, kBitsPerByte * bit_ps());
      } else if (phase_ == Phase::tx_shifting && !dr_full_) {
        dr_ = static_cast<uint8_t>(value);
        dr_full_ = true;
      } else {
        why = name_ + "_DR written outside an address or transmit phase (SB " + std::to_string(sb_) + ")";
        return false;
      }
      sr1_read_ = false;
      break;
    default: break;
  }
  update_irq();
  return true;
}

}  // namespace emulators::stm32f4
