#pragma once
// USART1-6 (RM0090 section 30) in asynchronous mode: DR write -> TDR ->
// shift register, TXE when TDR is free, TC when the last frame's stop bit
// ends; RX bytes from the far side arrive one frame time apart and set RXNE
// (ORE when RXNE was still set); the TXE, TC and RXNE interrupts. Frame time
// from BRR (OVER8 = 0 or 1), the APB clock, word length M and STOP bits.
// Not modelled (setting them stops the run): parity, LIN, smartcard,
// IrDA, half-duplex, synchronous mode, hardware flow control, DMA, wake-up,
// the IDLE flag. PE, FE and NF are not detected here: the far side says
// which received bytes carry them (receive()), and they are set with RXNE
// and cleared by an SR read followed by a DR read, as ORE is.
#include <cstdint>
#include <deque>
#include <functional>
#include <string>

#include "emulators/stm32f4/nvic.hpp"
#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/rcc.hpp"
#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace usart {
constexpr uint32_t SR = 0x00, DR = 0x04, BRR = 0x08, CR1 = 0x0C, CR2 = 0x10, CR3 = 0x14, GTPR = 0x18;
constexpr uint32_t PE = 1u << 0, FE = 1u << 1, NF = 1u << 2, ORE = 1u << 3, IDLE = 1u << 4,
                   RXNE = 1u << 5, TC = 1u << 6, TXE = 1u << 7;
constexpr uint32_t CR1_RE = 1u << 2, CR1_TE = 1u << 3, CR1_RXNEIE = 1u << 5, CR1_TCIE = 1u << 6,
                   CR1_TXEIE = 1u << 7, CR1_M = 1u << 12, CR1_UE = 1u << 13, CR1_OVER8 = 1u << 15;
constexpr uint32_t CR3_EIE = 1u << 0;
}  // namespace usart

// Where an instance sits: its number (1..6), base, bus, enable bit and IRQ.
struct UsartInstance {
  int number;
  uint32_t base;
  rcc::Bus bus;
  uint32_t enable_bit;
  int irq;
};
const UsartInstance& usart_instance(int number);  // 1..6

struct TxByte {
  uint8_t byte;
  uint64_t end_ps;  // when its stop bit ended on the wire
};

struct UsartStats {
  uint64_t tx_bytes = 0;
  uint64_t rx_bytes = 0;      // delivered into RDR
  uint64_t rx_overruns = 0;   // arrived while RXNE was set (lost)
  uint64_t rx_dropped = 0;    // arrived while the receiver was off
};

class Usart : public Peripheral {
 public:
  Usart(const UsartInstance& where, const SimClock& clock, const Rcc& rcc, Nvic& nvic);
  void reset();

  std::string_view name() const override { return name_; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  // Time-driven state changes (shift register done, RX arrival).
  void advance();
  uint64_t next_event_ps() const;

  // Far side. TX bytes go to the callback as their frame ends.
  void on_tx(std::function<void(const TxByte&)> cb) { on_tx_ = std::move(cb); }
  // Queues bytes on the RX line: they start at once (or after the bytes
  // queued before) and land in RDR one frame time apart, each with the SR
  // error flags `sr_errors` (a subset of PE | FE | NF).
  void receive(const uint8_t* bytes, size_t n, uint32_t sr_errors = 0);
  // Frame time at the current BRR and clock, 0 when the USART is not set up.
  uint64_t frame_ps() const;
  uint32_t baud() const;  // 0 when BRR is 0
  const UsartStats& stats() const { return stats_; }

 private:
  uint32_t kernel_hz() const;
  void start_shift();
  void update_irq();

  UsartInstance where_;
  std::string name_;
  const SimClock& clock_;
  const Rcc& rcc_;
  Nvic& nvic_;
  uint32_t sr_ = usart::TXE | usart::TC;
  uint32_t brr_ = 0, cr1_ = 0, cr2_ = 0, cr3_ = 0, gtpr_ = 0;
  bool tdr_full_ = false;
  uint8_t tdr_ = 0;
  bool shifting_ = false;
  uint8_t shift_byte_ = 0;
  uint64_t shift_end_ps_ = 0;
  uint8_t rdr_ = 0;
  struct LineByte {
    uint8_t value;
    uint32_t sr_errors;
  };
  std::deque<LineByte> rx_line_;     // bytes waiting on the line
  uint64_t rx_next_end_ps_ = kNever; // when the first of them completes
  bool sr_read_since_ore_ = false;
  UsartStats stats_;
  std::function<void(const TxByte&)> on_tx_;
};

}  // namespace emulators::stm32f4
