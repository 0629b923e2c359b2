# One subfolder per component under test, mirroring the source tree.
file(GLOB _parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *)
list(SORT _parts)
foreach(part IN LISTS _parts)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${part}
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
