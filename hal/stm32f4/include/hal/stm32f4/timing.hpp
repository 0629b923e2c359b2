#pragma once
// Register values derived from clock frequencies: pure constexpr arithmetic,
// so the host tests (tests/board/) check them against RM0090's worked
// examples and the board computes them at run time from the clock tree it
// actually got (HSE + PLL, or the HSI fallback).
#include <cstdint>

namespace hal::stm32f4::timing {

// ---- PLL (RM0090 6.3.2 RCC_PLLCFGR) --------------------------------------
struct PllConfig {
  uint32_t m = 0;  // input divider, 2..63: VCO input 1..2 MHz (2 MHz limits jitter)
  uint32_t n = 0;  // VCO multiplier, 50..432: VCO output 100..432 MHz
  uint32_t p = 0;  // system clock divider: 2, 4, 6 or 8
  uint32_t q = 0;  // USB/SDIO divider, 2..15: 48 MHz for USB
};
struct PllResult {
  bool ok = false;
  uint32_t sysclk_hz = 0;
  uint32_t usb_hz = 0;
  uint32_t pllcfgr = 0;  // M, N, P, Q fields (source bit added by the caller)
};
constexpr uint32_t kMaxSysclkHz = 168'000'000u;

constexpr PllResult pll(uint32_t source_hz, PllConfig c) {
  PllResult r;
  if (c.m < 2 || c.m > 63 || c.n < 50 || c.n > 432 || c.q < 2 || c.q > 15) return r;
  if (c.p != 2 && c.p != 4 && c.p != 6 && c.p != 8) return r;
  if (source_hz % c.m != 0) return r;
  const uint32_t vco_in = source_hz / c.m;
  if (vco_in < 1'000'000u || vco_in > 2'000'000u) return r;
  const uint64_t vco_out = uint64_t{vco_in} * c.n;
  if (vco_out < 100'000'000u || vco_out > 432'000'000u) return r;
  r.sysclk_hz = static_cast<uint32_t>(vco_out / c.p);
  r.usb_hz = static_cast<uint32_t>(vco_out / c.q);
  if (r.sysclk_hz > kMaxSysclkHz) return r;
  r.pllcfgr = c.m | (c.n << 6) | (((c.p / 2) - 1) << 16) | (c.q << 24);
  r.ok = true;
  return r;
}

// AHB/APB prescaler encodings (RCC_CFGR HPRE/PPREx).
constexpr uint32_t ppre_bits(uint32_t divider) {
  switch (divider) {
    case 1: return 0b000;
    case 2: return 0b100;
    case 4: return 0b101;
    case 8: return 0b110;
    case 16: return 0b111;
    default: return 0xFFFFFFFFu;
  }
}
// Timers on an APB bus run at twice its clock unless the prescaler is 1 (RM0090 6.2).
constexpr uint32_t timer_clock_hz(uint32_t hclk_hz, uint32_t apb_divider) {
  return apb_divider == 1 ? hclk_hz : 2u * (hclk_hz / apb_divider);
}

// FLASH_ACR wait states at 2.7..3.6 V (RM0090 table 10): one per 30 MHz.
constexpr uint32_t flash_wait_states(uint32_t hclk_hz) {
  return hclk_hz == 0 ? 0 : (hclk_hz - 1) / 30'000'000u;
}

// ---- USART (RM0090 30.3.4, oversampling by 16) ---------------------------
struct UsartBaud {
  bool ok = false;
  uint16_t brr = 0;         // mantissa << 4 | fraction (sixteenths)
  uint32_t actual_baud = 0;
  uint32_t error_ppm = 0;
};
constexpr uint32_t kUsartMaxBaudErrorPpm = 20'000;  // 2 %: half of the receiver's tolerance

constexpr UsartBaud usart_baud(uint32_t pclk_hz, uint32_t baud) {
  UsartBaud r;
  if (baud == 0) return r;
  // With OVER8 = 0 the 12.4 fixed-point USARTDIV is exactly pclk / baud in sixteenths.
  const uint32_t div = static_cast<uint32_t>((uint64_t{pclk_hz} + baud / 2) / baud);
  if (div < 16 || div > 0xFFFF) return r;
  r.brr = static_cast<uint16_t>(div);
  r.actual_baud = static_cast<uint32_t>((uint64_t{pclk_hz} + div / 2) / div);
  const uint32_t diff = r.actual_baud > baud ? r.actual_baud - baud : baud - r.actual_baud;
  r.error_ppm = static_cast<uint32_t>(uint64_t{diff} * 1'000'000u / baud);
  r.ok = r.error_ppm <= kUsartMaxBaudErrorPpm;
  return r;
}

// ---- I2C (RM0090 27.6.8 CCR, 27.6.9 TRISE) --------------------------------
struct I2cTiming {
  bool ok = false;
  uint32_t freq_mhz = 0;   // CR2.FREQ
  uint32_t ccr = 0;        // whole CCR register (F/S bit included)
  uint32_t trise = 0;
  uint32_t actual_hz = 0;  // SCL frequency these values give (ignoring rise time)
};
constexpr uint32_t kI2cStandardMaxHz = 100'000u;
constexpr uint32_t kI2cFastMaxHz = 400'000u;

// Rounds CCR up, so the bus never runs faster than asked. Fast mode uses
// DUTY = 0 (t_low = 2 t_high), which needs no particular PCLK1 multiple.
constexpr I2cTiming i2c_timing(uint32_t pclk1_hz, uint32_t scl_hz) {
  I2cTiming r;
  if (scl_hz == 0 || scl_hz > kI2cFastMaxHz) return r;
  r.freq_mhz = pclk1_hz / 1'000'000u;
  const bool fast = scl_hz > kI2cStandardMaxHz;
  if (r.freq_mhz < (fast ? 4u : 2u) || r.freq_mhz > 42u) return r;
  const uint32_t parts = fast ? 3u : 2u;
  uint32_t ccr = (pclk1_hz + parts * scl_hz - 1) / (parts * scl_hz);
  const uint32_t min_ccr = fast ? 1u : 4u;
  if (ccr < min_ccr) ccr = min_ccr;
  if (ccr > 0xFFFu) return r;
  r.actual_hz = pclk1_hz / (parts * ccr);
  // Maximum rise time: 1000 ns standard, 300 ns fast; TRISE = t_r / t_pclk + 1.
  const uint32_t rise_ns = fast ? 300u : 1000u;
  r.trise = static_cast<uint32_t>(uint64_t{pclk1_hz} * rise_ns / 1'000'000'000u) + 1u;
  r.ccr = ccr | (fast ? (1u << 15) : 0u);
  r.ok = r.trise <= 0x3Fu;
  return r;
}

// ---- SPI (RM0090 28.5.1 CR1.BR) ------------------------------------------
struct SpiPrescaler {
  bool ok = false;
  uint32_t br = 0;         // divider = 2^(br + 1), br = 0..7
  uint32_t actual_hz = 0;
};
// The fastest SCK not above max_hz.
constexpr SpiPrescaler spi_prescaler(uint32_t pclk_hz, uint32_t max_hz) {
  SpiPrescaler r;
  for (uint32_t br = 0; br < 8; ++br) {
    const uint32_t hz = pclk_hz >> (br + 1);
    if (hz <= max_hz) {
      r.ok = hz > 0;
      r.br = br;
      r.actual_hz = hz;
      return r;
    }
  }
  return r;
}

// ---- PWM for ESCs (RM0090 17.3.9) ----------------------------------------
// The counter ticks at 1 MHz so that CCRn is the pulse width in microseconds.
struct PwmTiming {
  bool ok = false;
  uint32_t psc = 0;
  uint32_t arr = 0;             // period_us - 1
  uint32_t period_us = 0;
  uint32_t actual_rate_mhz = 0;  // frame rate in millihertz
};
constexpr uint32_t kPwmTickHz = 1'000'000u;

constexpr PwmTiming pwm_timing(uint32_t timer_clk_hz, uint32_t frame_rate_hz) {
  PwmTiming r;
  if (frame_rate_hz == 0 || timer_clk_hz % kPwmTickHz != 0) return r;
  const uint32_t prescale = timer_clk_hz / kPwmTickHz;
  if (prescale == 0 || prescale > 0x10000u) return r;
  const uint32_t period = kPwmTickHz / frame_rate_hz;
  if (period < 2 || period > 0x10000u) return r;
  r.psc = prescale - 1;
  r.arr = period - 1;
  r.period_us = period;
  r.actual_rate_mhz = static_cast<uint32_t>(uint64_t{kPwmTickHz} * 1000u / period);
  r.ok = true;
  return r;
}

// ---- bxCAN bit timing (RM0090 32.7.7) -------------------------------------
struct CanTiming {
  bool ok = false;
  uint32_t btr = 0;               // BRP, TS1, TS2, SJW fields (mode bits clear)
  uint32_t prescaler = 0;         // time quantum = prescaler / pclk1
  uint32_t quanta = 0;            // per bit: 1 + ts1 + ts2
  uint32_t ts1 = 0, ts2 = 0;
  uint32_t sample_point_permille = 0;
};

// Exact bit rate only; among the splits, the sample point closest to the
// target (CiA 301 recommends 87.5 %), with more quanta preferred on a tie.
constexpr uint32_t kCanMaxBitrate = 1'000'000u;  // ISO 11898-1 classic CAN

constexpr CanTiming can_timing(uint32_t pclk1_hz, uint32_t bitrate,
                               uint32_t target_sample_permille = 875) {
  CanTiming best;
  if (bitrate == 0 || bitrate > kCanMaxBitrate) return best;
  uint32_t best_err = 0xFFFFFFFFu;
  for (uint32_t quanta = 25; quanta >= 8; --quanta) {
    const uint64_t per_bit = uint64_t{bitrate} * quanta;
    if (pclk1_hz % per_bit != 0) continue;
    const uint32_t brp = static_cast<uint32_t>(pclk1_hz / per_bit);
    if (brp < 1 || brp > 1024) continue;
    for (uint32_t ts2 = 1; ts2 <= 8; ++ts2) {
      const uint32_t ts1 = quanta - 1 - ts2;
      if (ts1 < 1 || ts1 > 16) continue;
      const uint32_t sp = (1 + ts1) * 1000u / quanta;
      const uint32_t err = sp > target_sample_permille ? sp - target_sample_permille
                                                       : target_sample_permille - sp;
      if (err < best_err) {
        best_err = err;
        best.ok = true;
        best.prescaler = brp;
        best.quanta = quanta;
        best.ts1 = ts1;
        best.ts2 = ts2;
        best.sample_point_permille = sp;
      }
    }
  }
  if (best.ok) {
    const uint32_t sjw = 1;
    best.btr = (best.prescaler - 1) | ((best.ts1 - 1) << 16) | ((best.ts2 - 1) << 20) |
               ((sjw - 1) << 24);
  }
  return best;
}

}  // namespace hal::stm32f4::timing
