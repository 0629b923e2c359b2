#include "emulators/stm32f4/address_map.hpp"

namespace emulators::stm32f4 {

namespace {
struct Block {
  uint32_t first;
  uint32_t last;
  std::string_view name;
};

// RM0090 rev 19, table 1 (STM32F405xx/07xx register boundary addresses).
constexpr Block kBlocks[] = {
    {0x00000000u, 0x000FFFFFu, "flash alias at 0 (BOOT pins: main flash)"},
    {0x08000000u, 0x080FFFFFu, "main flash"},
    {0x10000000u, 0x1000FFFFu, "CCM data RAM"},
    {0x1FFF0000u, 0x1FFF77FFu, "system memory (boot loader)"},
    {0x1FFF7800u, 0x1FFF7A0Fu, "OTP area"},
    {0x1FFF7A10u, 0x1FFF7A1Bu, "unique device ID"},
    {0x1FFF7A22u, 0x1FFF7A23u, "flash size register"},
    {0x1FFFC000u, 0x1FFFC00Fu, "option bytes"},
    {0x20000000u, 0x2001BFFFu, "SRAM1"},
    {0x2001C000u, 0x2001FFFFu, "SRAM2"},
    {0x22000000u, 0x23FFFFFFu, "SRAM bit-band alias"},
    {0x40000000u, 0x400003FFu, "TIM2"},
    {0x40000400u, 0x400007FFu, "TIM3"},
    {0x40000800u, 0x40000BFFu, "TIM4"},
    {0x40000C00u, 0x40000FFFu, "TIM5"},
    {0x40001000u, 0x400013FFu, "TIM6"},
    {0x40001400u, 0x400017FFu, "TIM7"},
    {0x40001800u, 0x40001BFFu, "TIM12"},
    {0x40001C00u, 0x40001FFFu, "TIM13"},
    {0x40002000u, 0x400023FFu, "TIM14"},
    {0x40002800u, 0x40002BFFu, "RTC & BKP registers"},
    {0x40002C00u, 0x40002FFFu, "WWDG"},
    {0x40003000u, 0x400033FFu, "IWDG"},
    {0x40003400u, 0x400037FFu, "I2S2ext"},
    {0x40003800u, 0x40003BFFu, "SPI2/I2S2"},
    {0x40003C00u, 0x40003FFFu, "SPI3/I2S3"},
    {0x40004000u, 0x400043FFu, "I2S3ext"},
    {0x40004400u, 0x400047FFu, "USART2"},
    {0x40004800u, 0x40004BFFu, "USART3"},
    {0x40004C00u, 0x40004FFFu, "UART4"},
    {0x40005000u, 0x400053FFu, "UART5"},
    {0x40005400u, 0x400057FFu, "I2C1"},
    {0x40005800u, 0x40005BFFu, "I2C2"},
    {0x40005C00u, 0x40005FFFu, "I2C3"},
    {0x40006400u, 0x400067FFu, "CAN1"},
    {0x40006800u, 0x40006BFFu, "CAN2"},
    {0x40007000u, 0x400073FFu, "PWR"},
    {0x40007400u, 0x400077FFu, "DAC"},
    {0x40010000u, 0x400103FFu, "TIM1"},
    {0x40010400u, 0x400107FFu, "TIM8"},
    {0x40011000u, 0x400113FFu, "USART1"},
    {0x40011400u, 0x400117FFu, "USART6"},
    {0x40012000u, 0x400123FFu, "ADC1-ADC2-ADC3"},
    {0x40012C00u, 0x40012FFFu, "SDIO"},
    {0x40013000u, 0x400133FFu, "SPI1"},
    {0x40013800u, 0x40013BFFu, "SYSCFG"},
    {0x40013C00u, 0x40013FFFu, "EXTI"},
    {0x40014000u, 0x400143FFu, "TIM9"},
    {0x40014400u, 0x400147FFu, "TIM10"},
    {0x40014800u, 0x40014BFFu, "TIM11"},
    {0x40020000u, 0x400203FFu, "GPIOA"},
    {0x40020400u, 0x400207FFu, "GPIOB"},
    {0x40020800u, 0x40020BFFu, "GPIOC"},
    {0x40020C00u, 0x40020FFFu, "GPIOD"},
    {0x40021000u, 0x400213FFu, "GPIOE"},
    {0x40021400u, 0x400217FFu, "GPIOF"},
    {0x40021800u, 0x40021BFFu, "GPIOG"},
    {0x40021C00u, 0x40021FFFu, "GPIOH"},
    {0x40022000u, 0x400223FFu, "GPIOI"},
    {0x40023000u, 0x400233FFu, "CRC"},
    {0x40023800u, 0x40023BFFu, "RCC"},
    {0x40023C00u, 0x40023FFFu, "FLASH interface"},
    {0x40024000u, 0x40024FFFu, "BKPSRAM"},
    {0x40026000u, 0x400263FFu, "DMA1"},
    {0x40026400u, 0x400267FFu, "DMA2"},
    {0x40028000u, 0x400293FFu, "Ethernet MAC"},
    {0x40040000u, 0x4007FFFFu, "USB OTG HS"},
    {0x42000000u, 0x43FFFFFFu, "peripheral bit-band alias"},
    {0x50000000u, 0x5003FFFFu, "USB OTG FS"},
    {0x50050000u, 0x500503FFu, "DCMI"},
    {0x50060000u, 0x500603FFu, "CRYP"},
    {0x50060400u, 0x500607FFu, "HASH"},
    {0x50060800u, 0x50060BFFu, "RNG"},
    {0x60000000u, 0x9FFFFFFFu, "FSMC banks"},
    {0xA0000000u, 0xA0000FFFu, "FSMC control registers"},
    {0xE0000000u, 0xE0000FFFu, "ITM"},
    {0xE0001000u, 0xE0001FFFu, "DWT"},
    {0xE0002000u, 0xE0002FFFu, "FPB"},
    {0xE000E000u, 0xE000EFFFu, "System Control Space (NVIC/SCB/SysTick)"},
    {0xE0040000u, 0xE0040FFFu, "TPIU"},
    {0xE0042000u, 0xE00423FFu, "DBGMCU"},
};
}  // namespace

std::string_view block_name(uint32_t address) {
  for (const Block& b : kBlocks) {
    if (address >= b.first && address <= b.last) return b.name;
  }
  return {};
}

}  // namespace emulators::stm32f4
