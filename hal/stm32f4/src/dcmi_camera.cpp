#include "hal/stm32f4/dcmi_camera.hpp"

#include "hal/stm32f4/board_config.hpp"
#include "hal/stm32f4/cpu.hpp"
#include "hal/stm32f4/gpio_pins.hpp"
#include "hal/stm32f4/regs/dcmi.hpp"
#include "hal/stm32f4/regs/dma.hpp"
#include "hal/stm32f4/regs/rcc.hpp"

namespace hal::stm32f4 {
namespace {

constexpr uint8_t kStream = 1;   // DCMI: DMA2 stream 1 channel 1 (RM0090 table 43)
constexpr uint32_t kChannel = 1;
constexpr uint32_t kStreamOff = kStream * dma::kStreamStride;
constexpr uint32_t kDmaFifoWords = 4;
constexpr uint32_t kDmaStopPolls = 10'000u;
// OV7670 default timing (datasheet fig. 6, COM10 = 0): VSYNC high in vertical
// blanking, HREF high while pixels are valid, data stable on PCLK rising.
constexpr uint32_t kDcmiPolarity = dcmi::cr::VSPOL | dcmi::cr::PCKPOL;
// MCO1 = HSI / 1 = 16 MHz on PA8: the OV7670 XCLK accepts 10..48 MHz.
constexpr uint32_t kMco1Hsi = 0;

volatile uint32_t& stream(dma::StreamReg r) { return reg(dma::kDma2Base, r, kStreamOff); }

uint32_t bytes_per_pixel(hal::PixelFormat f) {
  switch (f) {
    case hal::PixelFormat::yuv422:
    case hal::PixelFormat::rgb565: return 2;
    case hal::PixelFormat::gray8: return 0;  // not a format the OV7670 streams
  }
  return 0;
}

}  // namespace

void DcmiCamera::attach_buffers(uint8_t* memory, size_t bytes) {
  memory_ = memory;
  memory_bytes_ = bytes;
}

hal::Status DcmiCamera::start(const hal::CameraFormat& format) {
  stop();
  const uint32_t bpp = bytes_per_pixel(format.format);
  const uint32_t bytes = uint32_t{format.width} * format.height * bpp;
  // NDTR counts 32-bit words, at most 65535 per transfer.
  if (bpp == 0 || bytes == 0 || bytes % 4 != 0 || bytes / 4 > 0xFFFFu) return hal::Status::bad_arg;
  const size_t fit = memory_ == nullptr ? 0 : memory_bytes_ / bytes;
  if (fit < 2) return hal::Status::bad_arg;  // the image reserved too little
  format_ = format;
  frame_bytes_ = bytes;

  reg(rcc::kBase, rcc::Reg::AHB2ENR) = reg(rcc::kBase, rcc::Reg::AHB2ENR) | rcc::ahb2enr::DCMI;
  reg(rcc::kBase, rcc::Reg::AHB1ENR) = reg(rcc::kBase, rcc::Reg::AHB1ENR) | rcc::ahb1enr::DMA2;
  for (const config::PinId& pin : config::kDcmiPins) configure_alternate(pin, config::kDcmiAf);
  configure_alternate(config::kCameraXclk, 0);
  modify(reg(rcc::kBase, rcc::Reg::CFGR),
         field_mask(rcc::cfgr::MCO1_SHIFT, 2) | field_mask(rcc::cfgr::MCO1PRE_SHIFT, 3),
         field(kMco1Hsi, rcc::cfgr::MCO1_SHIFT, 2));

  slots_.reset(static_cast<uint8_t>(fit > kMaxBuffers ? kMaxBuffers : fit));
  frames_ = 0;
  errors_ = 0;
  reg(dcmi::kBase, dcmi::Reg::CR) = dcmi::cr::CM_SNAPSHOT | kDcmiPolarity;
  reg(dcmi::kBase, dcmi::Reg::ICR) = 0x1F;
  reg(dcmi::kBase, dcmi::Reg::IER) = dcmi::irq::OVR | dcmi::irq::ERR | dcmi::irq::FRAME;
  reg(dcmi::kBase, dcmi::Reg::CR) = reg(dcmi::kBase, dcmi::Reg::CR) | dcmi::cr::ENABLE;
  running_ = true;
  cpu::nvic_enable(Irq::dma2_stream1, config::kDcmiIrqPriority);
  cpu::nvic_enable(Irq::dcmi, config::kDcmiIrqPriority);
  {
    cpu::IrqLock lock;
    arm(slots_.start_capture());
  }
  return hal::Status::ok;
}

void DcmiCamera::abort_dma() {
  volatile uint32_t& cr = stream(dma::StreamReg::CR);
  cr = cr & ~dma::cr::EN;
  for (uint32_t i = 0; i < kDmaStopPolls && (cr & dma::cr::EN) != 0; ++i) {
  }
  reg(dma::kDma2Base, dma::Reg::LIFCR) = dma::flag::ALL << dma::flag_shift(kStream);
}

void DcmiCamera::arm(int8_t index) {
  if (index == FrameSlots::kNone) return;
  abort_dma();
  stream(dma::StreamReg::PAR) =
      static_cast<uint32_t>(dcmi::kBase + offset_of(dcmi::Reg::DR));
  stream(dma::StreamReg::M0AR) =
      static_cast<uint32_t>(reinterpret_cast<uintptr_t>(memory_ + size_t(index) * frame_bytes_));
  stream(dma::StreamReg::NDTR) = frame_bytes_ / 4;
  stream(dma::StreamReg::FCR) = dma::fcr::DMDIS | dma::fcr::FTH_FULL;
  stream(dma::StreamReg::CR) =
      field(kChannel, dma::cr::CHSEL_SHIFT, 3) | field(dma::cr::PL_VERY_HIGH, dma::cr::PL_SHIFT, 2) |
      field(dma::cr::SIZE_WORD, dma::cr::MSIZE_SHIFT, 2) |
      field(dma::cr::SIZE_WORD, dma::cr::PSIZE_SHIFT, 2) | dma::cr::MINC | dma::cr::TCIE |
      dma::cr::TEIE | field(dma::cr::DIR_PERIPH_TO_MEM, dma::cr::DIR_SHIFT, 2);
  stream(dma::StreamReg::CR) = stream(dma::StreamReg::CR) | dma::cr::EN;
  // Snapshot mode: capture starts at the next frame start and clears itself.
  reg(dcmi::kBase, dcmi::Reg::CR) = reg(dcmi::kBase, dcmi::Reg::CR) | dcmi::cr::CAPTURE;
}

void DcmiCamera::on_dma_irq() {
  const uint32_t flags =
      (reg(dma::kDma2Base, dma::Reg::LISR) >> dma::flag_shift(kStream)) & dma::flag::ALL;
  reg(dma::kDma2Base, dma::Reg::LIFCR) = flags << dma::flag_shift(kStream);
  if (!running_ || slots_.capturing() == FrameSlots::kNone) return;
  if ((flags & dma::flag::TEIF) != 0) {
    errors_ = errors_ + 1;
    arm(slots_.capturing());  // the same buffer, from the next frame
    return;
  }
  if ((flags & dma::flag::TCIF) == 0) return;
  const int8_t done = slots_.complete();
  frames_ = frames_ + 1;
  sequence_[done] = frames_;
  captured_us_[done] = clock_.now_us();
  arm(slots_.start_capture());
}

void DcmiCamera::on_dcmi_irq() {
  const uint32_t mis = reg(dcmi::kBase, dcmi::Reg::MIS);
  reg(dcmi::kBase, dcmi::Reg::ICR) = mis;
  if (!running_) return;
  bool restart = (mis & (dcmi::irq::OVR | dcmi::irq::ERR)) != 0;
  // Frame end with more words outstanding than the DMA FIFO holds: the sensor
  // sent a shorter frame than start() was told, and the DMA would wait forever.
  // A stream with nothing transferred yet was armed by the transfer-complete
  // handler after this frame had been fully received: not an error.
  if ((mis & dcmi::irq::FRAME) != 0 && slots_.capturing() != FrameSlots::kNone) {
    const uint32_t left = stream(dma::StreamReg::NDTR);
    if (left > kDmaFifoWords && left < frame_bytes_ / 4) restart = true;
  }
  if (restart) {
    errors_ = errors_ + 1;
    arm(slots_.capturing());
  }
}

bool DcmiCamera::acquire(hal::FrameView& out) {
  cpu::IrqLock lock;
  if (!running_) return false;
  const int8_t i = slots_.acquire();
  if (i == FrameSlots::kNone) return false;
  out.data = memory_ + size_t(i) * frame_bytes_;
  out.width = format_.width;
  out.height = format_.height;
  out.stride_bytes = frame_bytes_ / format_.height;
  out.format = format_.format;
  out.sequence = sequence_[i];
  out.captured_us = captured_us_[i];
  arm(slots_.start_capture());  // capture paused for want of a buffer: resume
  return true;
}

void DcmiCamera::release() {
  cpu::IrqLock lock;
  slots_.release();
  if (running_) arm(slots_.start_capture());
}

void DcmiCamera::stop() {
  if (!running_) return;
  cpu::IrqLock lock;
  running_ = false;
  reg(dcmi::kBase, dcmi::Reg::CR) =
      reg(dcmi::kBase, dcmi::Reg::CR) & ~(dcmi::cr::CAPTURE | dcmi::cr::ENABLE);
  reg(dcmi::kBase, dcmi::Reg::IER) = 0;
  abort_dma();  // the counters stay readable until the next start()
}

hal::CameraStats DcmiCamera::stats() const {
  hal::CameraStats s;
  s.frames = frames_;
  s.dropped = slots_.dropped();
  s.errors = errors_;
  return s;
}

}  // namespace hal::stm32f4
