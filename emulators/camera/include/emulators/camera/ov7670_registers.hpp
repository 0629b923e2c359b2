#pragma once
// The OV7670's SCCB register map: the registers the emulator models, their
// reset values and the bits that decide what the sensor streams.
//
// Sources: OmniVision OV7670/OV7171 datasheet v1.4 (register table, "default"
// column; SCCB slave address 0x42/0x43 = 7-bit 0x21) and the OV7670
// Implementation Guide v1.0 (resolution and frame-rate settings). Registers
// the emulator does not model (gamma, AEC/AGC, colour matrix) are still
// stored, so a firmware can write and read them back; they have no effect on
// the delivered image.
#include <array>
#include <cstdint>

namespace emulators::camera::ov7670 {

constexpr uint8_t kAddress7 = 0x21;  // SCCB write id 0x42 >> 1
constexpr uint8_t kProductIdHigh = 0x76;  // PID
constexpr uint8_t kProductIdLow = 0x73;   // VER
constexpr uint8_t kManufacturerHigh = 0x7F;  // MIDH
constexpr uint8_t kManufacturerLow = 0xA2;   // MIDL

enum class Reg : uint8_t {
  gain = 0x00,
  vref = 0x03,        // VSTART/VSTOP low bits
  com3 = 0x0C,        // bit2 DCW enable, bit3 scale enable
  pid = 0x0A,         // read only
  ver = 0x0B,         // read only
  clkrc = 0x11,       // bit6 external clock directly, [5:0] prescaler
  com7 = 0x12,        // bit7 reset, bit5 CIF, bit4 QVGA, bit3 QCIF, bit2 RGB, bit0 raw
  com8 = 0x13,
  com10 = 0x15,
  hstart = 0x17,
  hstop = 0x18,
  vstart = 0x19,
  vstop = 0x1A,
  midh = 0x1C,        // read only
  midl = 0x1D,        // read only
  mvfp = 0x1E,        // mirror / vertical flip
  href = 0x32,
  tslb = 0x3A,        // bit3: with COM13 bit0, the YUV byte order
  com13 = 0x3D,       // bit0: UV swap (with TSLB bit3)
  com14 = 0x3E,       // bit4 DCW/scaling PCLK enable, bit3 manual scaling, [2:0] PCLK divider
  com15 = 0x40,       // [5:4] RGB 555/565 (with COM7 RGB)
  dblv = 0x6B,        // [7:6] PLL: bypass, x4, x6, x8
  scaling_xsc = 0x70,
  scaling_ysc = 0x71,
  scaling_dcwctr = 0x72,    // [5:4] vertical, [1:0] horizontal down-sampling 1/2/4/8
  scaling_pclk_div = 0x73,  // [3:0] DSP clock divider 1/2/4/8/16
  scaling_pclk_delay = 0xA2,
};
static_assert(sizeof(Reg) == 1, "SCCB sub-addresses are one byte");

constexpr uint8_t reg(Reg r) { return static_cast<uint8_t>(r); }

// Bits the emulator decodes.
namespace bits {
constexpr uint8_t com7_reset = 0x80;
constexpr uint8_t com7_cif = 0x20;
constexpr uint8_t com7_qvga = 0x10;
constexpr uint8_t com7_qcif = 0x08;
constexpr uint8_t com7_rgb = 0x04;
constexpr uint8_t com7_raw = 0x01;
constexpr uint8_t com3_dcw_enable = 0x04;
constexpr uint8_t com3_scale_enable = 0x08;
constexpr uint8_t com14_dcw_pclk_enable = 0x10;
constexpr uint8_t com14_manual_scaling = 0x08;
constexpr uint8_t com14_pclk_div_mask = 0x07;
constexpr uint8_t com15_format_mask = 0x30;
constexpr uint8_t com15_rgb565 = 0x10;
constexpr uint8_t clkrc_external_direct = 0x40;
constexpr uint8_t clkrc_prescaler_mask = 0x3F;
constexpr uint8_t tslb_uv_first = 0x08;
constexpr uint8_t com13_uv_swap = 0x01;
constexpr uint8_t pclk_div_mask = 0x0F;
}  // namespace bits

// Power-on / COM7-reset values (datasheet register table). Registers not
// listed reset to 0x00.
struct RegisterDefault {
  Reg reg;
  uint8_t value;
};
inline constexpr std::array<RegisterDefault, 23> kResetDefaults = {{
    {Reg::pid, kProductIdHigh},
    {Reg::ver, kProductIdLow},
    {Reg::midh, kManufacturerHigh},
    {Reg::midl, kManufacturerLow},
    {Reg::clkrc, 0x80},
    {Reg::com7, 0x00},
    {Reg::com3, 0x00},
    {Reg::com8, 0x8F},
    {Reg::hstart, 0x11},
    {Reg::hstop, 0x61},
    {Reg::vstart, 0x03},
    {Reg::vstop, 0x7B},
    {Reg::href, 0x80},
    {Reg::tslb, 0x0D},
    {Reg::com13, 0x88},
    {Reg::com14, 0x00},
    {Reg::com15, 0xC0},
    {Reg::dblv, 0x0A},
    {Reg::scaling_xsc, 0x3A},
    {Reg::scaling_ysc, 0x35},
    {Reg::scaling_dcwctr, 0x11},
    {Reg::scaling_pclk_div, 0x08},
    {Reg::scaling_pclk_delay, 0x02},
}};

constexpr bool is_read_only(uint8_t r) {
  return r == reg(Reg::pid) || r == reg(Reg::ver) || r == reg(Reg::midh) ||
         r == reg(Reg::midl);
}

// Frame timing (datasheet "VGA frame timing"): a frame is 510 lines of 784
// pixel times, and YUV/RGB565 take two PCLKs per pixel, so one frame lasts
// 2 * 784 * 510 cycles of the internal clock
//   f_int = f_xclk * PLL / (CLKRC[5:0] + 1)   (f_xclk when CLKRC bit6 is set)
// With XCLK = 24 MHz, PLL bypassed and prescaler 1 that is 33 320 us (30.01 fps).
// The DCW down-sampling modes keep the VGA timing (the PCLK divider only gates
// the pixel clock), so every supported mode has the same frame period.
constexpr uint32_t kLinePixelTimes = 784;
constexpr uint32_t kFrameLines = 510;
constexpr uint32_t kPclkPerPixel = 2;

}  // namespace emulators::camera::ov7670
