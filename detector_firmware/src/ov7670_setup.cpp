#include "detector/ov7670_setup.hpp"

namespace detector {

namespace {

// QQVGA YUV422 (YUYV), 30 fps with XCLK = 24 MHz.
// Sources: OV7670/OV7171 Implementation Guide v1.0 (QQVGA: DCW and PCLK
// divided by 4, scaling factors, pixel-clock delay) and datasheet v1.4
// register descriptions (clock tree, output order, window).
constexpr RegisterWrite kQqvgaYuv[] = {
    {0x11, 0x00},  // CLKRC: prescaler 1 -> f_int = 24 MHz = VGA YUV at 30 fps
    {0x6B, 0x0A},  // DBLV: PLL bypassed (the prescaler alone sets the rate)
    {0x12, 0x00},  // COM7: YUV output, VGA base timing (down-sampled below)
    {0x0C, 0x04},  // COM3: DCW (down-sample/crop/window) enable
    {0x3E, 0x1A},  // COM14: DCW PCLK enable, manual scaling, PCLK / 4
    {0x70, 0x3A},  // SCALING_XSC: horizontal scale factor (guide value)
    {0x71, 0x35},  // SCALING_YSC: vertical scale factor (guide value)
    {0x72, 0x22},  // SCALING_DCWCTR: down-sample by 4 vertically and horizontally
    {0x73, 0xF2},  // SCALING_PCLK_DIV: DSP clock / 4, matching the DCW
    {0xA2, 0x02},  // SCALING_PCLK_DELAY: guide value
    {0x3A, 0x04},  // TSLB: Y first (bit3 = 0) -> with COM13 bit0 = 0: Y U Y V
    {0x3D, 0x88},  // COM13: gamma on, UV auto-adjust, no UV swap
    {0x40, 0xC0},  // COM15: full output range 00..FF (the model reads raw Y)
    {0x17, 0x16},  // HSTART  \  HREF window of the QQVGA set-up
    {0x18, 0x04},  // HSTOP    | (implementation guide / common drivers)
    {0x32, 0xA4},  // HREF     |
    {0x19, 0x02},  // VSTART   |
    {0x1A, 0x7A},  // VSTOP    |
    {0x03, 0x0A},  // VREF    /
};

}  // namespace

const RegisterWrite* qqvga_yuv_table(size_t& count) {
  count = sizeof(kQqvgaYuv) / sizeof(kQqvgaYuv[0]);
  return kQqvgaYuv;
}

const char* to_string(CameraSetupStatus s) {
  switch (s) {
    case CameraSetupStatus::ok: return "ok";
    case CameraSetupStatus::no_answer: return "no_answer";
    case CameraSetupStatus::wrong_id: return "wrong_id";
    case CameraSetupStatus::write_failed: return "write_failed";
    case CameraSetupStatus::verify_failed: return "verify_failed";
  }
  return "?";
}

CameraSetupResult setup_ov7670(hal::I2cMaster& sccb, hal::Clock& clock,
                               const CameraSetupTiming& timing) {
  CameraSetupResult r;
  auto read_reg = [&](uint8_t reg, uint8_t& value) {
    ++r.transactions;
    return sccb.read_regs(ov7670::kAddress7, reg, &value, 1, timing.sccb_timeout_us);
  };

  ++r.transactions;
  if (sccb.write_reg(ov7670::kAddress7, ov7670::kRegCom7, ov7670::kCom7Reset,
                     timing.sccb_timeout_us) != hal::Status::ok) {
    r.status = CameraSetupStatus::no_answer;
    r.reg = ov7670::kRegCom7;
    return r;
  }
  clock.sleep_until_us(clock.now_us() + timing.reset_wait_us);

  uint8_t pid = 0, ver = 0;
  bool answered = false;
  for (uint8_t attempt = 0; attempt < timing.id_attempts && !answered; ++attempt) {
    if (attempt > 0) clock.sleep_until_us(clock.now_us() + timing.reset_wait_us / 2);
    answered = read_reg(ov7670::kRegPid, pid) == hal::Status::ok &&
               read_reg(ov7670::kRegVer, ver) == hal::Status::ok;
  }
  if (!answered) {
    r.status = CameraSetupStatus::no_answer;
    r.reg = ov7670::kRegPid;
    return r;
  }
  if (pid != ov7670::kExpectedPid || ver != ov7670::kExpectedVer) {
    r.status = CameraSetupStatus::wrong_id;
    r.reg = pid != ov7670::kExpectedPid ? ov7670::kRegPid : ov7670::kRegVer;
    r.value = pid != ov7670::kExpectedPid ? pid : ver;
    return r;
  }

  size_t n = 0;
  const RegisterWrite* table = qqvga_yuv_table(n);
  for (size_t i = 0; i < n; ++i) {
    ++r.transactions;
    if (sccb.write_reg(ov7670::kAddress7, table[i].reg, table[i].value,
                       timing.sccb_timeout_us) != hal::Status::ok) {
      r.status = CameraSetupStatus::write_failed;
      r.reg = table[i].reg;
      return r;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    uint8_t v = 0;
    if (read_reg(table[i].reg, v) != hal::Status::ok || v != table[i].value) {
      r.status = CameraSetupStatus::verify_failed;
      r.reg = table[i].reg;
      r.value = v;
      return r;
    }
  }
  r.status = CameraSetupStatus::ok;
  return r;
}

}  // namespace detector
