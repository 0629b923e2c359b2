#pragma once
// SPI1-3 as full-duplex masters (RM0090 section 28): DR write -> TX buffer
// -> shift register (TXE at once when it is free), each frame of 8 or 16
// bits (DFF) takes its bits at PCLK / 2^(BR+1), then the far side's MISO
// word lands in DR with RXNE (OVR when RXNE was still set); BSY while
// shifting; the TXE and RXNE interrupts. No far side attached: MISO idles
// high (the port pulls it up), so every word reads all ones.
// Not modelled (setting them stops the run): slave mode, bidirectional
// and receive-only modes, CRC, TI frame format, DMA, I2S, the error
// interrupt and MODF (software slave management is required).
#include <cstdint>
#include <functional>
#include <string>

#include "emulators/stm32f4/nvic.hpp"
#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/rcc.hpp"
#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace spi {
constexpr uint32_t CR1 = 0x00, CR2 = 0x04, SR = 0x08, DR = 0x0C, CRCPR = 0x10, RXCRCR = 0x14,
                   TXCRCR = 0x18, I2SCFGR = 0x1C, I2SPR = 0x20;
constexpr uint32_t RXNE = 1u << 0, TXE = 1u << 1, OVR = 1u << 6, BSY = 1u << 7;
}  // namespace spi

// How frames go on the wire (CR1): their size, clock polarity and phase,
// and bit order.
struct SpiFormat {
  uint8_t bits = 8;
  bool cpol = false;
  bool cpha = false;
  bool lsb_first = false;
};

struct SpiInstance {
  int number;
  uint32_t base;
  rcc::Bus bus;
  uint32_t enable_bit;
  int irq;
};
const SpiInstance& spi_instance(int number);  // 1..3

class Spi : public Peripheral {
 public:
  // The far side: the word clocked out on MOSI and the time its last bit
  // ended; returns the word clocked in on MISO.
  using Exchange = std::function<uint16_t(uint16_t mosi, uint64_t end_ps)>;

  Spi(const SpiInstance& where, const SimClock& clock, const Rcc& rcc, Nvic& nvic);
  std::string_view name() const override { return name_; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  void advance();
  uint64_t next_event_ps() const { return shifting_ ? shift_end_ps_ : kNever; }
  void attach(Exchange far_side) { far_side_ = std::move(far_side); }
  bool attached() const { return static_cast<bool>(far_side_); }
  uint32_t sck_hz() const;
  SpiFormat format() const;
  int number() const { return where_.number; }
  uint64_t words() const { return words_; }

 private:
  uint64_t frame_ps() const;
  void start_shift();
  void update_irq();

  SpiInstance where_;
  std::string name_;
  const SimClock& clock_;
  const Rcc& rcc_;
  Nvic& nvic_;
  uint32_t cr1_ = 0, cr2_ = 0, sr_ = spi::TXE;
  bool txbuf_full_ = false;
  uint16_t txbuf_ = 0;
  bool shifting_ = false;
  uint16_t shift_word_ = 0;
  uint64_t shift_end_ps_ = 0;
  uint16_t rxbuf_ = 0;
  bool sr_read_since_ovr_ = false;
  uint64_t words_ = 0;
  Exchange far_side_;
};

}  // namespace emulators::stm32f4
