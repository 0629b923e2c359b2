#include "hal/stm32f4/i2c_master.hpp"

#include "hal/stm32f4/cpu.hpp"
#include "hal/stm32f4/gpio_pins.hpp"
#include "hal/stm32f4/regs/i2c.hpp"
#include "hal/stm32f4/timing.hpp"

namespace hal::stm32f4 {

using i2c::Reg;
using hal::Status;

Status I2cMasterPort::init(const config::I2cPins& pins, uint32_t pclk1_hz) {
  pins_ = pins;
  pclk1_hz_ = pclk1_hz;
  const timing::I2cTiming t = timing::i2c_timing(pclk1_hz, pins.scl_hz);
  if (!t.ok) return Status::bad_arg;
  scl_hz_ = t.actual_hz;
  // Open drain with the internal pull-ups as a fallback for boards without
  // external ones (they are ~40 kOhm: too weak for 400 kHz on their own).
  configure_alternate(pins.scl, config::kI2cAf, gpio::Pull::up, true);
  configure_alternate(pins.sda, config::kI2cAf, gpio::Pull::up, true);
  program_timing();
  ready_ = true;
  return Status::ok;
}

void I2cMasterPort::program_timing() {
  const timing::I2cTiming t = timing::i2c_timing(pclk1_hz_, pins_.scl_hz);
  reg(base_, Reg::CR1) = i2c::cr1::SWRST;
  reg(base_, Reg::CR1) = 0;
  reg(base_, Reg::CR2) = field(t.freq_mhz, i2c::cr2::FREQ_SHIFT, 6);
  reg(base_, Reg::CCR) = t.ccr;
  reg(base_, Reg::TRISE) = t.trise;
  reg(base_, Reg::CR1) = i2c::cr1::PE;
}

Status I2cMasterPort::wait_sr1(uint32_t mask, hal::TimeUs deadline) {
  volatile uint32_t& sr1 = reg(base_, Reg::SR1);
  while (true) {
    const uint32_t s = sr1;
    if ((s & i2c::sr1::AF) != 0) {
      sr1 = ~i2c::sr1::AF & 0xFFFFu;  // rc_w0 flags: write 0 to clear
      ++stats_.nacks;
      return Status::nack;
    }
    if ((s & i2c::sr1::ARLO) != 0) {
      sr1 = ~i2c::sr1::ARLO & 0xFFFFu;
      ++stats_.arbitration_lost;
      return Status::error;
    }
    if ((s & i2c::sr1::BERR) != 0) {
      sr1 = ~i2c::sr1::BERR & 0xFFFFu;
      ++stats_.bus_errors;
      return Status::error;
    }
    if ((s & mask) == mask) return Status::ok;
    if (clock_.now_us() >= deadline) {
      ++stats_.timeouts;
      return Status::timeout;
    }
  }
}

Status I2cMasterPort::wait_cr1_clear(uint32_t mask, hal::TimeUs deadline) {
  while ((reg(base_, Reg::CR1) & mask) != 0) {
    if (clock_.now_us() >= deadline) {
      ++stats_.timeouts;
      return Status::timeout;
    }
  }
  return Status::ok;
}

void I2cMasterPort::clear_addr() {
  // ADDR clears on reading SR1 then SR2 (RM0090 27.6.6).
  const uint32_t sr1 = reg(base_, Reg::SR1);
  const uint32_t sr2 = reg(base_, Reg::SR2);
  (void)sr1;
  (void)sr2;
}

Status I2cMasterPort::start_and_address(uint8_t address_byte, hal::TimeUs deadline) {
  volatile uint32_t& cr1 = reg(base_, Reg::CR1);
  cr1 = cr1 | i2c::cr1::START;
  if (const Status s = wait_sr1(i2c::sr1::SB, deadline); s != Status::ok) return s;
  reg(base_, Reg::DR) = address_byte;
  return wait_sr1(i2c::sr1::ADDR, deadline);
}

Status I2cMasterPort::write_phase(const uint8_t* tx, size_t n, hal::TimeUs deadline) {
  clear_addr();
  if (n == 0) return Status::ok;  // an address-only probe: no byte, so no BTF
  for (size_t i = 0; i < n; ++i) {
    if (const Status s = wait_sr1(i2c::sr1::TXE, deadline); s != Status::ok) return s;
    reg(base_, Reg::DR) = tx[i];
  }
  return wait_sr1(i2c::sr1::BTF, deadline);
}

Status I2cMasterPort::read_phase(uint8_t* rx, size_t n, hal::TimeUs deadline) {
  volatile uint32_t& cr1 = reg(base_, Reg::CR1);
  volatile uint32_t& dr = reg(base_, Reg::DR);
  if (n == 1) {
    cr1 = cr1 & ~i2c::cr1::ACK;
    {
      // STOP must follow the ADDR clear before the byte completes (errata ES0182 2.4.2).
      cpu::IrqLock lock;
      clear_addr();
      cr1 = cr1 | i2c::cr1::STOP;
    }
    if (const Status s = wait_sr1(i2c::sr1::RXNE, deadline); s != Status::ok) return s;
    rx[0] = static_cast<uint8_t>(dr);
    return Status::ok;
  }
  if (n == 2) {
    {
      cpu::IrqLock lock;
      clear_addr();
      cr1 = cr1 & ~i2c::cr1::ACK;  // with POS set: NACK applies to the second byte
    }
    if (const Status s = wait_sr1(i2c::sr1::BTF, deadline); s != Status::ok) return s;
    {
      cpu::IrqLock lock;
      cr1 = cr1 | i2c::cr1::STOP;
      rx[0] = static_cast<uint8_t>(dr);
    }
    // The last byte moves from the shift register to DR: RXNE says when.
    if (const Status s = wait_sr1(i2c::sr1::RXNE, deadline); s != Status::ok) return s;
    rx[1] = static_cast<uint8_t>(dr);
    cr1 = cr1 & ~i2c::cr1::POS;
    return Status::ok;
  }
  clear_addr();
  size_t i = 0;
  for (; n - i > 3; ++i) {
    if (const Status s = wait_sr1(i2c::sr1::RXNE, deadline); s != Status::ok) return s;
    rx[i] = static_cast<uint8_t>(dr);
  }
  // Three left: byte N-2 in DR, N-1 in the shift register once BTF is set.
  if (const Status s = wait_sr1(i2c::sr1::BTF, deadline); s != Status::ok) return s;
  cr1 = cr1 & ~i2c::cr1::ACK;
  rx[i++] = static_cast<uint8_t>(dr);
  if (const Status s = wait_sr1(i2c::sr1::BTF, deadline); s != Status::ok) return s;
  {
    cpu::IrqLock lock;
    cr1 = cr1 | i2c::cr1::STOP;
    rx[i++] = static_cast<uint8_t>(dr);
  }
  if (const Status s = wait_sr1(i2c::sr1::RXNE, deadline); s != Status::ok) return s;
  rx[i] = static_cast<uint8_t>(dr);
  return Status::ok;
}

Status I2cMasterPort::transfer(uint8_t addr7, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                               size_t n_rx, uint32_t timeout_us) {
  if (!ready_) return Status::closed;
  if (addr7 > 0x7F || (n_tx > 0 && tx == nullptr) || (n_rx > 0 && rx == nullptr) ||
      timeout_us == 0) {
    return Status::bad_arg;
  }
  ++stats_.transfers;
  const hal::TimeUs deadline = clock_.now_us() + timeout_us;
  while ((reg(base_, Reg::SR2) & i2c::sr2::BUSY) != 0) {
    if (clock_.now_us() >= deadline) {
      ++stats_.timeouts;
      return finish(Status::timeout);
    }
  }
  volatile uint32_t& cr1 = reg(base_, Reg::CR1);
  cr1 = (cr1 & ~i2c::cr1::POS) | i2c::cr1::ACK;
  const uint8_t write_address = static_cast<uint8_t>(addr7 << 1);
  if (n_tx > 0 || n_rx == 0) {
    if (const Status s = start_and_address(write_address, deadline); s != Status::ok)
      return finish(s);
    if (const Status s = write_phase(tx, n_tx, deadline); s != Status::ok) return finish(s);
  }
  if (n_rx > 0) {
    if (n_rx == 2) cr1 = cr1 | i2c::cr1::POS;
    if (const Status s = start_and_address(static_cast<uint8_t>(write_address | 1u), deadline);
        s != Status::ok) {
      return finish(s);
    }
    if (const Status s = read_phase(rx, n_rx, deadline); s != Status::ok) return finish(s);
  } else {
    cr1 = cr1 | i2c::cr1::STOP;
  }
  // The next START must wait until this STOP is on the bus.
  return finish(wait_cr1_clear(i2c::cr1::STOP, deadline));
}

Status I2cMasterPort::finish(Status s) {
  volatile uint32_t& cr1 = reg(base_, Reg::CR1);
  if (s == Status::nack || s == Status::error) {
    cr1 = cr1 | i2c::cr1::STOP;
  } else if (s == Status::timeout) {
    recover_bus();
  }
  cr1 = cr1 & ~i2c::cr1::POS;
  return s;
}

void I2cMasterPort::recover_bus() {
  ++stats_.recoveries;
  reg(base_, Reg::CR1) = 0;  // release the pins from the peripheral
  // Nine SCL pulses at ~50 kHz let a target finish the byte it is sending
  // and release SDA (UM10204 3.1.16), then a STOP by hand.
  write_pin(pins_.scl, true);
  write_pin(pins_.sda, true);
  configure_pin(pins_.scl, gpio::Mode::output, gpio::Pull::up, gpio::Speed::low, true);
  configure_pin(pins_.sda, gpio::Mode::output, gpio::Pull::up, gpio::Speed::low, true);
  const auto half_period = [this] {
    const hal::TimeUs until = clock_.now_us() + 10;
    while (clock_.now_us() < until) {
    }
  };
  for (int i = 0; i < 9 && !read_pin(pins_.sda); ++i) {
    write_pin(pins_.scl, false);
    half_period();
    write_pin(pins_.scl, true);
    half_period();
  }
  write_pin(pins_.sda, false);
  half_period();
  write_pin(pins_.sda, true);
  half_period();
  configure_alternate(pins_.scl, config::kI2cAf, gpio::Pull::up, true);
  configure_alternate(pins_.sda, config::kI2cAf, gpio::Pull::up, true);
  program_timing();
}

}  // namespace hal::stm32f4
