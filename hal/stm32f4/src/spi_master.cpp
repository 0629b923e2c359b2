#include "hal/stm32f4/spi_master.hpp"

#include "hal/stm32f4/gpio_pins.hpp"
#include "hal/stm32f4/regs/spi.hpp"
#include "hal/stm32f4/timing.hpp"

namespace hal::stm32f4 {

using spi::Reg;
using hal::Status;

Status SpiMasterPort::init(const config::SpiPins& pins, uint32_t pclk_hz) {
  pins_ = pins;
  const timing::SpiPrescaler p = timing::spi_prescaler(pclk_hz, pins.max_hz);
  if (!p.ok) return Status::bad_arg;
  sck_hz_ = p.actual_hz;
  for (uint8_t i = 0; i < pins.cs_count; ++i) {
    write_pin(pins.cs[i], true);
    configure_pin(pins.cs[i], gpio::Mode::output, gpio::Pull::none, gpio::Speed::high);
  }
  configure_alternate(pins.sck, pins.af);
  configure_alternate(pins.miso, pins.af, gpio::Pull::up);
  configure_alternate(pins.mosi, pins.af);
  // Software slave management with SSI high keeps the master from MODF.
  reg(base_, Reg::CR1) = 0;
  reg(base_, Reg::CR2) = 0;
  reg(base_, Reg::CR1) = spi::cr1::MSTR | spi::cr1::SSM | spi::cr1::SSI |
                         field(p.br, spi::cr1::BR_SHIFT, 3) | spi::cr1::SPE;
  ready_ = true;
  return Status::ok;
}

bool SpiMasterPort::wait_sr(uint32_t mask, bool set) {
  volatile uint32_t& sr = reg(base_, Reg::SR);
  for (uint32_t i = 0; i < config::kSpiByteTimeoutPolls; ++i) {
    if (((sr & mask) != 0) == set) return true;
  }
  return false;
}

Status SpiMasterPort::transfer(uint8_t cs, const uint8_t* tx, uint8_t* rx, size_t n) {
  if (!ready_) return Status::closed;
  if (cs >= pins_.cs_count) return Status::bad_arg;
  ++stats_.transfers;
  volatile uint32_t& dr = reg(base_, Reg::DR);
  // Drain a byte left over from an aborted transfer so rx[0] is this one's.
  if ((reg(base_, Reg::SR) & spi::sr::RXNE) != 0) (void)static_cast<uint32_t>(dr);
  write_pin(pins_.cs[cs], false);
  Status result = Status::ok;
  for (size_t i = 0; i < n; ++i) {
    if (!wait_sr(spi::sr::TXE, true)) {
      result = Status::timeout;
      break;
    }
    dr = tx != nullptr ? tx[i] : 0u;
    if (!wait_sr(spi::sr::RXNE, true)) {
      result = Status::timeout;
      break;
    }
    const auto byte = static_cast<uint8_t>(dr);
    if (rx != nullptr) rx[i] = byte;
    ++stats_.bytes;
  }
  if (result == Status::ok && !wait_sr(spi::sr::BSY, false)) result = Status::timeout;
  if ((reg(base_, Reg::SR) & spi::sr::OVR) != 0) {
    // OVR clears on reading DR then SR (RM0090 28.4.8).
    (void)static_cast<uint32_t>(dr);
    (void)static_cast<uint32_t>(reg(base_, Reg::SR));
    ++stats_.overruns;
    if (result == Status::ok) result = Status::overrun;
  }
  write_pin(pins_.cs[cs], true);
  if (result == Status::timeout) ++stats_.timeouts;
  return result;
}

}  // namespace hal::stm32f4
