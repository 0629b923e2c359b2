# tools: the offline video tools built on the model library and the rig's
# parts (each subfolder one tool, in dependency order).
if(RIG_BOARD_BUILD OR RIG_FUZZ)
  return()  # host-only code
endif()
add_subdirectory(replay)   # lgmd-replay: the paper's video simulation
add_subdirectory(stimgen)  # lgmd-stimgen: synthetic stimuli
add_subdirectory(openloop) # lgmd-openloop: the detector firmware fed a video
add_subdirectory(eval)     # lgmd-eval: the evaluation on generated stimulus sets
add_subdirectory(board_standin) # stm32f4-standin: a board image free-running as a stand-in board
