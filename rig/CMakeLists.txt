# rig: every subfolder with a CMakeLists.txt is one component (one job each).
if(RIG_BOARD_BUILD)
  return()  # host-only code
endif()
if(RIG_FUZZ)  # only the loaders of files a user or a scenario names
  add_subdirectory(scenario)
  add_subdirectory(world)
  return()
endif()
file(GLOB _parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *)
list(SORT _parts)
foreach(part IN LISTS _parts)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${part}
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
