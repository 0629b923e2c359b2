# Tests of tools/, one subfolder per tool.
add_subdirectory(replay)
add_subdirectory(stimgen)
add_subdirectory(openloop)
add_subdirectory(eval)
add_subdirectory(board_standin)
