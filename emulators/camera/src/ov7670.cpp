#include "emulators/camera/ov7670.hpp"

namespace emulators::camera {

using namespace ov7670;

Ov7670::Ov7670(uint32_t xclk_hz) : xclk_hz_(xclk_hz) { reset_registers(); }

void Ov7670::reset_registers() {
  regs_.fill(0);
  for (const auto& d : kResetDefaults) regs_[reg(d.reg)] = d.value;
  pointer_ = 0;
}

bus::Reply Ov7670::transfer(bus::TimeUs now_us, const uint8_t* tx, size_t n_tx, uint8_t* rx,
                            size_t n_rx) {
  last_access_us_ = now_us;
  if (fault_ == Ov7670Fault::absent) {
    ++stats_.refused;
    return bus::Reply::nack_address;
  }
  if (fault_ == Ov7670Fault::stuck) {
    ++stats_.refused;
    return bus::Reply::stuck;
  }
  if (now_us < settle_until_us_) {
    // Internal reset still running: the sensor does not acknowledge its id.
    ++stats_.refused;
    return bus::Reply::nack_address;
  }
  // SCCB carries one register per transaction.
  const bool is_write = n_tx == 2 && n_rx == 0;
  const bool is_read = n_tx <= 1 && n_rx == 1;
  const bool is_pointer_only = n_tx == 1 && n_rx == 0;
  if (!is_write && !is_read && !is_pointer_only) {
    ++stats_.refused;
    return bus::Reply::nack_data;
  }
  if (n_tx >= 1) pointer_ = tx[0];
  if (is_write) return write(now_us, tx[0], tx[1]);
  if (is_read) {
    rx[0] = read(pointer_);
    ++stats_.reads;
  }
  return bus::Reply::ack;
}

bus::Reply Ov7670::write(bus::TimeUs now_us, uint8_t r, uint8_t value) {
  ++stats_.writes;
  write_log_.push_back({now_us, r, value});
  last_write_us_ = now_us;
  if (is_read_only(r)) return bus::Reply::ack;  // the datasheet's R registers ignore writes
  if (r == reg(Reg::com7) && (value & bits::com7_reset) != 0) {
    reset_registers();  // bit7 self-clears: COM7 reads back its default
    ++stats_.resets;
    settle_until_us_ = now_us + kResetSettleUs;
    return bus::Reply::ack;
  }
  regs_[r] = value;
  return bus::Reply::ack;
}

uint8_t Ov7670::read(uint8_t r) const {
  if (fault_ == Ov7670Fault::wrong_id) {
    if (r == reg(Reg::pid)) return 0x77;
    if (r == reg(Reg::ver)) return 0x21;
  }
  return regs_[r];
}

bool Ov7670::streaming() const {
  if (fault_ == Ov7670Fault::absent || fault_ == Ov7670Fault::stuck) return false;
  return stop_after_frames_ == 0 || frames_delivered_ < stop_after_frames_;
}

namespace {

uint16_t downsample_factor(uint8_t code) { return static_cast<uint16_t>(1u << (code & 0x3u)); }

}  // namespace

SensorMode Ov7670::mode() const {
  SensorMode m;
  const uint8_t com7 = regs_[reg(Reg::com7)];
  const uint8_t com3 = regs_[reg(Reg::com3)];
  const uint8_t com14 = regs_[reg(Reg::com14)];
  const uint8_t com15 = regs_[reg(Reg::com15)];
  const uint8_t dcw = regs_[reg(Reg::scaling_dcwctr)];
  const uint8_t pclk_div = regs_[reg(Reg::scaling_pclk_div)];
  // Frame period from the clock tree (ov7670_registers.hpp); known even for
  // modes the emulator does not render, so the frame schedule keeps going.
  const uint8_t clkrc = regs_[reg(Reg::clkrc)];
  static constexpr uint32_t kPll[4] = {1, 4, 6, 8};
  const uint64_t f_int_hz =
      (clkrc & bits::clkrc_external_direct) != 0
          ? xclk_hz_
          : uint64_t{xclk_hz_} * kPll[regs_[reg(Reg::dblv)] >> 6] /
                ((clkrc & bits::clkrc_prescaler_mask) + 1u);
  const uint64_t cycles = uint64_t{kPclkPerPixel} * kLinePixelTimes * kFrameLines;
  m.frame_period_us = static_cast<uint32_t>((cycles * 1'000'000u + f_int_hz / 2) / f_int_hz);

  // Output format: COM7 bits 2 and 0 (datasheet: 00 YUV, 10 RGB, x1 Bayer).
  if ((com7 & bits::com7_raw) != 0) {
    m.why_unsupported = "COM7 selects raw/processed Bayer output (not modelled)";
    return m;
  }
  if ((com7 & bits::com7_rgb) != 0) {
    if ((com15 & bits::com15_format_mask) != bits::com15_rgb565) {
      m.why_unsupported = "COM7 selects RGB but COM15[5:4] is not RGB565 (RGB444/555 not modelled)";
      return m;
    }
    m.format = SensorFormat::rgb565;
  } else {
    m.format = SensorFormat::yuv422;
    const bool uv_first = (regs_[reg(Reg::tslb)] & bits::tslb_uv_first) != 0;
    const bool swap = (regs_[reg(Reg::com13)] & bits::com13_uv_swap) != 0;
    m.yuv_order = uv_first ? (swap ? YuvOrder::vyuy : YuvOrder::uyvy)
                           : (swap ? YuvOrder::yvyu : YuvOrder::yuyv);
  }

  // Size: one predefined format from COM7, then the DCW down-sampling.
  const int size_bits = ((com7 & bits::com7_cif) != 0) + ((com7 & bits::com7_qvga) != 0) +
                        ((com7 & bits::com7_qcif) != 0);
  if (size_bits > 1) {
    m.why_unsupported = "COM7 selects more than one of CIF, QVGA, QCIF";
    return m;
  }
  uint16_t w = 640, h = 480;
  if ((com7 & bits::com7_cif) != 0) { w = 352; h = 288; }
  if ((com7 & bits::com7_qvga) != 0) { w = 320; h = 240; }
  if ((com7 & bits::com7_qcif) != 0) { w = 176; h = 144; }
  if ((com3 & bits::com3_dcw_enable) != 0) {
    const uint16_t fx = downsample_factor(dcw);
    const uint16_t fy = downsample_factor(static_cast<uint8_t>(dcw >> 4));
    // The DSP's pixel clock must be divided by the same factor, or the sensor
    // emits each down-sampled pixel several times (garbled lines).
    const bool pclk_scaled = (com14 & bits::com14_dcw_pclk_enable) != 0;
    const uint16_t com14_div = static_cast<uint16_t>(1u << (com14 & bits::com14_pclk_div_mask));
    const uint16_t dsp_div = static_cast<uint16_t>(1u << (pclk_div & bits::pclk_div_mask & 0x7u));
    if (fx > 1 && (!pclk_scaled || com14_div != fx || dsp_div != fx)) {
      m.why_unsupported =
          "DCW down-samples by " + std::to_string(fx) +
          " but the PCLK divider (COM14 bit4 and [2:0], SCALING_PCLK_DIV[3:0]) does not";
      return m;
    }
    w = static_cast<uint16_t>(w / fx);
    h = static_cast<uint16_t>(h / fy);
  }
  m.width = w;
  m.height = h;

  m.supported = true;
  return m;
}

const char* to_string(YuvOrder o) {
  switch (o) {
    case YuvOrder::yuyv: return "YUYV";
    case YuvOrder::yvyu: return "YVYU";
    case YuvOrder::uyvy: return "UYVY";
    case YuvOrder::vyuy: return "VYUY";
  }
  return "?";
}

const char* to_string(SensorFormat f) { return f == SensorFormat::yuv422 ? "YUV422" : "RGB565"; }

}  // namespace emulators::camera
