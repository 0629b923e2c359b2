#pragma once
// DCMI (RM0090 section 15) in snapshot and continuous modes with hardware
// synchronisation and 8-bit data: a frame the far side sends arrives over its
// duration; a capture armed (CAPTURE) before the frame starts takes it,
// passing its words to DMA2 stream 1 as the frame ends; snapshot mode clears
// CAPTURE after one frame; FRAME at each captured frame's end, OVR when the
// DMA could not take every word, VSYNC at each frame start; RIS/IER/MIS/ICR
// and the DCMI interrupt line (IRQ 78). Words reach memory at the frame's
// end, not line by line.
// Not modelled (refused): crop, JPEG, embedded synchronisation, frame and
// byte selection (FCRC), 10/12/14-bit data, line interrupts.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "emulators/stm32f4/dma.hpp"
#include "emulators/stm32f4/nvic.hpp"
#include "emulators/stm32f4/peripheral.hpp"
#include "emulators/stm32f4/rcc.hpp"
#include "emulators/stm32f4/sim_clock.hpp"

namespace emulators::stm32f4 {

namespace dcmi {
constexpr uint32_t kBase = 0x50050000u;
constexpr uint32_t CR = 0x00, SR = 0x04, RIS = 0x08, IER = 0x0C, MIS = 0x10, ICR = 0x14, ESCR = 0x18,
                   ESUR = 0x1C, CWSTRT = 0x20, CWSIZE = 0x24, DR = 0x28;
constexpr uint32_t CAPTURE = 1u << 0, CM_SNAPSHOT = 1u << 1, ENABLE = 1u << 14;
constexpr uint32_t FRAME = 1u << 0, OVR = 1u << 1, ERR = 1u << 2, VSYNC = 1u << 3, LINE = 1u << 4;
constexpr int kIrq = 78;
}  // namespace dcmi

struct DcmiStats {
  uint64_t frames_sent = 0;      // by the far side
  uint64_t frames_captured = 0;
  uint64_t frames_missed = 0;    // no capture armed at the frame start
};

class Dcmi : public Peripheral {
 public:
  Dcmi(const SimClock& clock, const Rcc& rcc, Nvic& nvic, Dma2& dma);
  std::string_view name() const override { return "DCMI"; }
  bool read(uint32_t offset, unsigned size, uint32_t& value, std::string& why) override;
  bool write(uint32_t offset, unsigned size, uint32_t value, std::string& why) override;

  void advance();
  uint64_t next_event_ps() const;
  // The sensor sends one frame (its bytes in wire order) lasting duration_ps,
  // starting now or when the frame before it ends.
  void send_frame(std::vector<uint8_t> bytes, uint64_t duration_ps);
  const DcmiStats& stats() const { return stats_; }

 private:
  struct Frame {
    std::vector<uint8_t> bytes;
    uint64_t start_ps, end_ps;
    bool started = false, captured = false;
  };
  void update_irq();

  const SimClock& clock_;
  const Rcc& rcc_;
  Nvic& nvic_;
  Dma2& dma_;
  uint32_t cr_ = 0, ier_ = 0, ris_ = 0;
  std::deque<Frame> frames_;
  DcmiStats stats_;
};

}  // namespace emulators::stm32f4
