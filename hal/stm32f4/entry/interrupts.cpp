// The peripheral interrupt handlers of this port: each forwards to the
// driver instance inside the one Board that main() routed here.
#include "hal/stm32f4/board.hpp"
#include "hal/stm32f4/interrupts.hpp"

namespace hal::stm32f4 {
namespace {
Board* routed = nullptr;  // set once by main() before the first interrupt is enabled
}  // namespace

void route_interrupts(Board& board) { routed = &board; }

}  // namespace hal::stm32f4

using hal::stm32f4::routed;

extern "C" {
void SysTick_Handler() {
  if (routed != nullptr) routed->on_systick();
}
void USART1_IRQHandler() { routed->on_usart_irq(1); }
void USART2_IRQHandler() { routed->on_usart_irq(2); }
void USART3_IRQHandler() { routed->on_usart_irq(3); }
void UART4_IRQHandler() { routed->on_usart_irq(4); }
void UART5_IRQHandler() { routed->on_usart_irq(5); }
void USART6_IRQHandler() { routed->on_usart_irq(6); }
void CAN1_RX0_IRQHandler() { routed->on_can1_rx0(); }
void CAN1_SCE_IRQHandler() { routed->on_can1_sce(); }
void DMA2_Stream1_IRQHandler() { routed->on_camera_dma(); }
void DCMI_IRQHandler() { routed->on_camera_dcmi(); }
}
