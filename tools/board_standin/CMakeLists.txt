# stm32f4-standin: a board image in the STM32F407 emulator, free-running on
# the wall clock, its USARTs on PTYs and CAN1 on a SocketCAN interface: the
# stand-in for a real board (scripts/board-standin.sh --image, docs/boards.md).
add_executable(stm32f4-standin board_standin.cpp pty_pair.cpp)
target_link_libraries(stm32f4-standin PRIVATE rig_board hal_host_port)
rig_warnings(stm32f4-standin)
