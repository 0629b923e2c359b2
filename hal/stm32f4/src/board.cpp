#include "hal/stm32f4/board.hpp"

#include "hal/stm32f4/board_config.hpp"
#include "hal/stm32f4/interrupts.hpp"
#include "hal/stm32f4/regs/bxcan.hpp"
#include "hal/stm32f4/regs/memory_map.hpp"
#include "hal/stm32f4/regs/rcc.hpp"

// The image's frame-buffer pool (linker script; size set per image).
extern "C" uint8_t __frame_buffers_start[];
extern "C" uint8_t __frame_buffers_end[];

namespace hal::stm32f4 {
namespace {

namespace mm = memory_map;

struct UsartHw {
  uintptr_t base;
  Irq irq;
  bool apb2;
  uint32_t enable_bit;
};
constexpr UsartHw kUsartHw[6] = {
    {mm::kUsart1, Irq::usart1, true, rcc::apb2enr::USART1},
    {mm::kUsart2, Irq::usart2, false, rcc::apb1enr::USART2},
    {mm::kUsart3, Irq::usart3, false, rcc::apb1enr::USART3},
    {mm::kUart4, Irq::uart4, false, rcc::apb1enr::UART4},
    {mm::kUart5, Irq::uart5, false, rcc::apb1enr::UART5},
    {mm::kUsart6, Irq::usart6, true, rcc::apb2enr::USART6},
};
constexpr uintptr_t kI2cBase[3] = {mm::kI2c1, mm::kI2c2, mm::kI2c3};
constexpr uint32_t kI2cEnable[3] = {rcc::apb1enr::I2C1, rcc::apb1enr::I2C2, rcc::apb1enr::I2C3};
constexpr bool kSpiApb2[3] = {true, false, false};
constexpr uint32_t kSpiEnable[3] = {rcc::apb2enr::SPI1, rcc::apb1enr::SPI2, rcc::apb1enr::SPI3};

void enable_clock(rcc::Reg enr, uint32_t bits) {
  volatile uint32_t& r = reg(rcc::kBase, enr);
  r = r | bits;
  const uint32_t settle = r;
  (void)settle;
}

}  // namespace

Board::Board()
    : usart_{{kUsartHw[0].base, kUsartHw[0].irq}, {kUsartHw[1].base, kUsartHw[1].irq},
             {kUsartHw[2].base, kUsartHw[2].irq}, {kUsartHw[3].base, kUsartHw[3].irq},
             {kUsartHw[4].base, kUsartHw[4].irq}, {kUsartHw[5].base, kUsartHw[5].irq}},
      i2c_{{kI2cBase[0], clock_}, {kI2cBase[1], clock_}, {kI2cBase[2], clock_}},
      spi_{SpiMasterPort{mm::kSpi1}, SpiMasterPort{mm::kSpi2}, SpiMasterPort{mm::kSpi3}},
      can1_(bxcan::kCan1Base) {}

void Board::bring_up() {
  tree_ = bring_up_clocks(faults_.clock);
  clock_.start(tree_.hclk_hz, config::kSysTickHz);
  faults_.dwt_absent = !cycles_.start(tree_.hclk_hz);
  gpio_.init();
  camera_.attach_buffers(__frame_buffers_start,
                         static_cast<size_t>(__frame_buffers_end - __frame_buffers_start));
}

hal::Uart* Board::usart(uint8_t n) {
  if (n < 1 || n > 6 || !config::kUsart[n - 1].wired) return nullptr;
  const uint8_t i = n - 1;
  if (!usart_started_[i]) {
    usart_started_[i] = true;
    const config::UsartPins& pins = config::kUsart[i];
    enable_clock(kUsartHw[i].apb2 ? rcc::Reg::APB2ENR : rcc::Reg::APB1ENR, kUsartHw[i].enable_bit);
    configure_alternate(pins.tx, pins.af);
    configure_alternate(pins.rx, pins.af, gpio::Pull::up);
    const uint32_t pclk = kUsartHw[i].apb2 ? tree_.pclk2_hz : tree_.pclk1_hz;
    if (usart_[i].init(pclk, pins.baud, config::kUsartIrqPriority) != hal::Status::ok)
      ++faults_.usart_init_failures;
  }
  return &usart_[i];
}

hal::I2cMaster* Board::i2c(uint8_t n) {
  if (n < 1 || n > 3 || !config::kI2c[n - 1].wired) return nullptr;
  const uint8_t i = n - 1;
  if (!i2c_started_[i]) {
    i2c_started_[i] = true;
    enable_clock(rcc::Reg::APB1ENR, kI2cEnable[i]);
    if (i2c_[i].init(config::kI2c[i], tree_.pclk1_hz) != hal::Status::ok)
      ++faults_.i2c_init_failures;
  }
  return &i2c_[i];
}

hal::SpiMaster* Board::spi(uint8_t n) {
  if (n < 1 || n > 3 || !config::kSpi[n - 1].wired) return nullptr;
  const uint8_t i = n - 1;
  if (!spi_started_[i]) {
    spi_started_[i] = true;
    enable_clock(kSpiApb2[i] ? rcc::Reg::APB2ENR : rcc::Reg::APB1ENR, kSpiEnable[i]);
    const uint32_t pclk = kSpiApb2[i] ? tree_.pclk2_hz : tree_.pclk1_hz;
    if (spi_[i].init(config::kSpi[i], pclk) != hal::Status::ok) ++faults_.spi_init_failures;
  }
  return &spi_[i];
}

hal::CanBus* Board::can(uint8_t n) {
  if (n != 1) return nullptr;  // CAN2's pins are taken (config)
  if (!can_started_) {
    can_started_ = true;
    enable_clock(rcc::Reg::APB1ENR, rcc::apb1enr::CAN1);
    configure_alternate(config::kCan1Rx, config::kCanAf, gpio::Pull::up);
    configure_alternate(config::kCan1Tx, config::kCanAf);
    if (can1_.init(tree_.pclk1_hz, config::kCanBitrate, config::kCanIrqPriority) !=
        hal::Status::ok) {
      ++faults_.can_init_failures;
    }
  }
  return &can1_;
}

hal::PwmOut* Board::pwm() {
  if (!pwm_started_) {
    pwm_started_ = true;
    pwm_.attach(tree_.tim_apb2_hz);
    if (pwm_.configure(config::kPwmDefaultRateHz) != hal::Status::ok) ++faults_.pwm_init_failures;
  }
  return &pwm_;
}

hal::Camera* Board::camera() { return &camera_; }

uint32_t Board::unexpected_interrupts() const { return hal::stm32f4::unexpected_interrupts; }

}  // namespace hal::stm32f4
