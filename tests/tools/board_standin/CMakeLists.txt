# stm32f4-standin (tools/board_standin) with fc-firmware.elf on a PTY
# (label board: the image).
add_test(NAME tools.board_standin_console
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/console_test.sh $<TARGET_FILE:stm32f4-standin>
                 ${RIG_BOARD_IMAGES_DIR} ${CMAKE_CURRENT_BINARY_DIR}/console)
set_tests_properties(tools.board_standin_console PROPERTIES LABELS board TIMEOUT 120)
