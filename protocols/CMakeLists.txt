# protocols: wire formats only. No I/O, no heap, no exceptions; builds for
# the board and the host alike. Every .cpp in src/ is part of the library.
file(GLOB _protocol_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(_protocol_sources)
  add_library(protocols STATIC ${_protocol_sources})
  target_include_directories(protocols PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  rig_firmware_flags(protocols)
else()
  add_library(protocols INTERFACE)
  target_include_directories(protocols INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endif()
