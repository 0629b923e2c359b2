#pragma once
// DMA2 (RM0090 section 10): the register face of all eight streams (SxCR,
// NDTR, PAR, M0AR, M1AR, FCR; LISR/HISR and LIFCR/HIFCR), and transfers for
// the one request the port uses: stream 1, channel 1, DCMI -> memory, words,
// memory increment, normal mode. Words go to guest memory through the bus
// (SRAM only: the CCM is not on the DMA bus, so a target there, or outside
// SRAM, sets TEIF and disables the stream); NDTR counts down; TCIF and EN
// clear at zero; HTIF at half; the stream interrupt line with TCIE/HTIE/TEIE.
// Not modelled (enabling them stops the run): other streams and channels,
// memory-to-memory and memory-to-peripheral, circular and double-buffer
// modes, bursts, peripheral flow control, byte and half-word sizes, FIFO
// errors (FEIF) and direct mode errors (DMEIF).
#include <array>
#include <cstdint>
#include <string>

#include "emulators/stm32f4/nvic.hpp"
#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/rcc.hpp"
#include "emulators/stm32f4/semihosting.hpp"

namespace emulators::stm32f4 {

namespace dma {
constexpr uint32_t kDma2Base = 0x40026400u;
constexpr uint32_t LISR = 0x00, HISR = 0x04, LIFCR = 0x08, HIFCR = 0x0C, kStream0 = 0x10, kStride = 0x18;
constexpr uint32_t CR = 0x00, NDTR = 0x04, PAR = 0x08, M0AR = 0x0C, M1AR = 0x10, FCR = 0x14;
constexpr uint32_t EN = 1u << 0, TEIE = 1u << 2, HTIE = 1u << 3, TCIE = 1u << 4;
constexpr uint32_t FEIF = 1u << 0, DMEIF = 1u << 2, TEIF = 1u << 3, HTIF = 1u << 4, TCIF = 1u << 5;
constexpr int kIrqStream1 = 57;
constexpr unsigned flag_shift(int stream) {
  constexpr unsigned shifts[4] = {0, 6, 16, 22};
  return shifts[stream % 4];
}
}  // namespace dma

class Dma2 : public Peripheral {
 public:
  Dma2(const Rcc& rcc, Nvic& nvic, GuestMemory& memory);
  std::string_view name() const override { return "DMA2"; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  // A peripheral request on stream 1 channel 1 from the DCMI data register:
  // moves up to n words; returns how many the stream took (0 when it is off).
  size_t dcmi_words(const uint32_t* words, size_t n);
  bool stream_enabled(int s) const { return (streams_[static_cast<size_t>(s)].cr & dma::EN) != 0; }
  uint32_t ndtr(int s) const { return streams_[static_cast<size_t>(s)].ndtr; }

 private:
  struct Stream {
    uint32_t cr = 0, ndtr = 0, par = 0, m0ar = 0, m1ar = 0, fcr = 0x21;
    uint32_t start_ndtr = 0;
    uint32_t done = 0;  // words moved since EN
  };
  bool check_config(int s, uint32_t cr, std::string& why) const;
  void update_irq();

  const Rcc& rcc_;
  Nvic& nvic_;
  GuestMemory& memory_;
  std::array<Stream, 8> streams_{};
  std::array<uint32_t, 8> flags_{};
};

}  // namespace emulators::stm32f4
