// DCMI snapshot capture through DMA2 stream 1 (RM0090 15.5, 10.3): the
// frame lands in the armed buffer, NDTR counts down, TCIF and EN clear at
// the end, FRAME and VSYNC flags, a capture armed mid-frame waits for the
// next frame, short and long frames, a buffer outside SRAM gives TEIF.
#include "emulators/stm32f4/dcmi.hpp"
#include "emulators/stm32f4/dma.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace {

using namespace emulators::stm32f4;

class SramOnly : public GuestMemory {
 public:
  std::vector<uint8_t> sram = std::vector<uint8_t>(128 * 1024, 0);
  bool read(uint32_t a, void* out, size_t n) override {
    if (a < 0x20000000u || a + n > 0x20020000u) return false;
    std::memcpy(out, sram.data() + (a - 0x20000000u), n);
    return true;
  }
  bool write(uint32_t a, const void* in, size_t n) override {
    if (a < 0x20000000u || a + n > 0x20020000u) return false;
    std::memcpy(sram.data() + (a - 0x20000000u), in, n);
    return true;
  }
};

constexpr uint32_t kStream1 = dma::kStream0 + dma::kStride;
constexpr uint32_t kFrameBytes = 32 * 24 * 2;

struct Fixture {
  SimClock clock{168'000'000};
  Rcc rcc{8'000'000};
  Nvic nvic;
  SramOnly mem;
  Dma2 dma{rcc, nvic, mem};
  Dcmi dcmi{clock, rcc, nvic, dma};
  std::string why;
  Fixture() {
    EXPECT_TRUE(rcc.write(rcc::AHB1ENR, 4, 0x00100000u | (1u << 22), why)) << why;
    EXPECT_TRUE(rcc.write(rcc::AHB2ENR, 4, 1u, why)) << why;
  }
  uint32_t rd(Peripheral& p, uint32_t off) {
    uint32_t v = 0;
    EXPECT_TRUE(p.read(off, 4, v, why)) << why;
    return v;
  }
  void wr(Peripheral& p, uint32_t off, uint32_t v) { EXPECT_TRUE(p.write(off, 4, v, why)) << why; }
  // The port's DcmiCamera::arm: stream 1, channel 1, words, MINC, TCIE/TEIE, P2M.
  void arm(uint32_t buffer, uint32_t bytes = kFrameBytes) {
    wr(dma, kStream1 + dma::PAR, 0x50050028u);
    wr(dma, kStream1 + dma::M0AR, buffer);
    wr(dma, kStream1 + dma::NDTR, bytes / 4);
    wr(dma, kStream1 + dma::FCR, (1u << 2) | 3u);
    wr(dma, kStream1 + dma::CR, (1u << 25) | (3u << 16) | (2u << 13) | (2u << 11) | (1u << 10) | dma::TCIE | dma::TEIE);
    wr(dma, kStream1 + dma::CR, rd(dma, kStream1 + dma::CR) | dma::EN);
    wr(dcmi, dcmi::CR, rd(dcmi, dcmi::CR) | dcmi::CAPTURE);
  }
  void start() {
    wr(dcmi, dcmi::CR, dcmi::CM_SNAPSHOT | (1u << 7) | (1u << 5));
    wr(dcmi, dcmi::IER, dcmi::OVR | dcmi::ERR | dcmi::FRAME);
    wr(dcmi, dcmi::CR, rd(dcmi, dcmi::CR) | dcmi::ENABLE);
  }
  std::vector<uint8_t> pattern(size_t n, uint8_t seed) {
    std::vector<uint8_t> b(n);
    for (size_t i = 0; i < n; ++i) b[i] = static_cast<uint8_t>(seed + i * 7);
    return b;
  }
  void run_frames() {
    for (int i = 0; i < 10 && dcmi.next_event_ps() != kNever; ++i) {
      clock.advance_to_cycle(clock.cycle_at_or_after(dcmi.next_event_ps()));
      dcmi.advance();
    }
  }
};

TEST(Stm32f4DcmiDma, ASnapshotLandsInTheArmedBuffer) {
  Fixture f;
  f.start();
  f.arm(0x20001000u);
  const auto bytes = f.pattern(kFrameBytes, 3);
  f.dcmi.send_frame(bytes, 33'000'000'000ull);
  f.run_frames();
  EXPECT_EQ(std::memcmp(f.mem.sram.data() + 0x1000, bytes.data(), bytes.size()), 0);
  EXPECT_EQ(f.dma.ndtr(1), 0u);
  EXPECT_FALSE(f.dma.stream_enabled(1));
  EXPECT_TRUE((f.rd(f.dma, dma::LISR) >> dma::flag_shift(1)) & dma::TCIF);
  EXPECT_TRUE(f.nvic.irq_line(dma::kIrqStream1));
  EXPECT_TRUE(f.rd(f.dcmi, dcmi::RIS) & dcmi::FRAME);
  EXPECT_TRUE(f.nvic.irq_line(dcmi::kIrq));
  EXPECT_FALSE(f.rd(f.dcmi, dcmi::CR) & dcmi::CAPTURE);  // snapshot: one frame
  f.wr(f.dma, dma::LIFCR, 0x3Du << dma::flag_shift(1));
  EXPECT_FALSE(f.nvic.irq_line(dma::kIrqStream1));
  f.wr(f.dcmi, dcmi::ICR, 0x1F);
  EXPECT_FALSE(f.nvic.irq_line(dcmi::kIrq));
}

TEST(Stm32f4DcmiDma, ACaptureArmedMidFrameTakesTheNextFrame) {
  Fixture f;
  f.start();
  f.dcmi.send_frame(f.pattern(kFrameBytes, 1), 1'000'000'000);
  f.dcmi.send_frame(f.pattern(kFrameBytes, 2), 1'000'000'000);
  f.clock.advance_to_cycle(f.clock.cycle_at_or_after(500'000'000));
  f.dcmi.advance();  // the first frame has started
  f.arm(0x20002000u);
  f.run_frames();
  EXPECT_EQ(f.dcmi.stats().frames_missed, 1u);
  EXPECT_EQ(f.dcmi.stats().frames_captured, 1u);
  EXPECT_EQ(f.mem.sram[0x2000], 2);  // the second frame's first byte
}

TEST(Stm32f4DcmiDma, AShortFrameLeavesNdtrAndALongOneOverruns) {
  Fixture f;
  f.start();
  f.arm(0x20001000u);
  f.dcmi.send_frame(f.pattern(kFrameBytes / 2, 0), 1'000'000);
  f.run_frames();
  EXPECT_EQ(f.dma.ndtr(1), kFrameBytes / 8);
  EXPECT_TRUE(f.dma.stream_enabled(1));
  EXPECT_TRUE(f.rd(f.dcmi, dcmi::RIS) & dcmi::FRAME);
  f.wr(f.dma, kStream1 + dma::CR, 0);  // disable, re-arm for a longer frame
  f.arm(0x20001000u);
  f.dcmi.send_frame(f.pattern(kFrameBytes * 2, 0), 1'000'000);
  f.run_frames();
  EXPECT_TRUE(f.rd(f.dcmi, dcmi::RIS) & dcmi::OVR);
}

TEST(Stm32f4DcmiDma, ABufferOutsideSramIsATransferError) {
  Fixture f;
  f.start();
  f.arm(0x10000000u);  // CCM: not on the DMA bus
  f.dcmi.send_frame(f.pattern(64, 0), 1'000'000);
  f.run_frames();
  EXPECT_TRUE((f.rd(f.dma, dma::LISR) >> dma::flag_shift(1)) & dma::TEIF);
  EXPECT_FALSE(f.dma.stream_enabled(1));
}

TEST(Stm32f4DcmiDma, UnmodelledConfigurationsAreRefused) {
  Fixture f;
  EXPECT_FALSE(f.dcmi.write(dcmi::CR, 4, 1u << 2, f.why));  // CROP
  EXPECT_FALSE(f.dcmi.write(dcmi::IER, 4, dcmi::LINE, f.why));
  f.wr(f.dma, dma::kStream0 + dma::NDTR, 4);
  EXPECT_FALSE(f.dma.write(dma::kStream0 + dma::CR, 4, dma::EN, f.why));  // stream 0
  f.wr(f.dma, kStream1 + dma::PAR, 0x50050028u);
  f.wr(f.dma, kStream1 + dma::NDTR, 4);
  EXPECT_FALSE(f.dma.write(kStream1 + dma::CR, 4, (1u << 25) | (2u << 13) | (2u << 11) | (1u << 10) | (1u << 8) | dma::EN, f.why));  // CIRC
  EXPECT_NE(f.why.find("circular"), std::string::npos) << f.why;
}

}  // namespace
