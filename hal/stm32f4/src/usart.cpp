#include "hal/stm32f4/usart.hpp"

#include "hal/stm32f4/cpu.hpp"
#include "hal/stm32f4/regs/usart.hpp"
#include "hal/stm32f4/timing.hpp"

namespace hal::stm32f4 {

using usart::Reg;

hal::Status Usart::init(uint32_t pclk_hz, uint32_t baud, uint8_t irq_priority) {
  const timing::UsartBaud brr = timing::usart_baud(pclk_hz, baud);
  if (!brr.ok) return hal::Status::bad_arg;
  reg(base_, Reg::CR1) = 0;
  reg(base_, Reg::CR2) = 0;  // 1 stop bit
  reg(base_, Reg::CR3) = usart::cr3::EIE;
  reg(base_, Reg::BRR) = brr.brr;
  // 8N1, oversampling by 16, receive interrupt on; TXEIE only while bytes wait.
  reg(base_, Reg::CR1) = usart::cr1::UE | usart::cr1::TE | usart::cr1::RE | usart::cr1::RXNEIE;
  baud_ = baud;
  ready_ = true;
  cpu::nvic_enable(irq_, irq_priority);
  return hal::Status::ok;
}

void Usart::on_irq() {
  const uint32_t sr = reg(base_, Reg::SR);
  if ((sr & (usart::sr::RXNE | usart::sr::ORE)) != 0) {
    // Reading SR then DR clears RXNE and the error flags (RM0090 30.6.1).
    const auto byte = static_cast<uint8_t>(reg(base_, Reg::DR));
    if ((sr & usart::sr::ORE) != 0) rx_overruns_ = rx_overruns_ + 1;  // lost in hardware
    if ((sr & usart::sr::NF) != 0) noise_errors_ = noise_errors_ + 1;
    if ((sr & usart::sr::FE) != 0) {
      framing_errors_ = framing_errors_ + 1;
    } else if ((sr & usart::sr::PE) != 0) {
      parity_errors_ = parity_errors_ + 1;
    } else if ((sr & usart::sr::RXNE) != 0) {
      if (rx_.push(byte)) {
        rx_bytes_ = rx_bytes_ + 1;
      } else {
        rx_overruns_ = rx_overruns_ + 1;  // lost because nobody read the ring
      }
    }
  }
  volatile uint32_t& cr1 = reg(base_, Reg::CR1);
  if ((cr1 & usart::cr1::TXEIE) != 0 && (sr & usart::sr::TXE) != 0) {
    uint8_t byte;
    if (tx_.pop(byte)) {
      reg(base_, Reg::DR) = byte;
      tx_bytes_ = tx_bytes_ + 1;
    } else {
      cr1 = cr1 & ~usart::cr1::TXEIE;
    }
  }
}

size_t Usart::write(const uint8_t* data, size_t n) {
  if (!ready_ || data == nullptr) return 0;
  size_t accepted = 0;
  while (accepted < n && tx_.push(data[accepted])) ++accepted;
  if (accepted > 0) {
    // Interrupts off: the handler is the ring's other consumer and clears
    // TXEIE in the same register. Whatever the data register takes now
    // leaves at once; the TXE interrupt moves the rest. (QEMU 7.2's USART
    // model never raises TXE interrupts but always reports TXE set, so
    // there this loop sends everything.)
    cpu::IrqLock lock;
    move_to_data_register();
    if (!tx_.empty()) {
      volatile uint32_t& cr1 = reg(base_, Reg::CR1);
      cr1 = cr1 | usart::cr1::TXEIE;
    }
  }
  return accepted;
}

void Usart::move_to_data_register() {
  uint8_t byte;
  while ((reg(base_, Reg::SR) & usart::sr::TXE) != 0 && tx_.pop(byte)) {
    reg(base_, Reg::DR) = byte;
    tx_bytes_ = tx_bytes_ + 1;
  }
}

size_t Usart::read(uint8_t* data, size_t n) {
  if (data == nullptr) return 0;
  size_t got = 0;
  while (got < n && rx_.pop(data[got])) ++got;
  return got;
}

hal::UartStats Usart::stats() const {
  hal::UartStats s;
  s.rx_bytes = rx_bytes_;
  s.tx_bytes = tx_bytes_;
  s.rx_overruns = rx_overruns_;
  s.framing_errors = framing_errors_;
  s.noise_errors = noise_errors_;
  s.parity_errors = parity_errors_;
  return s;
}

}  // namespace hal::stm32f4
