# hal/stm32f4: the STM32F407VG port of hal::Board (board build only).
#
#   hal_stm32f4                       drivers and the Board (static library)
#   hal_stm32f4_entry                 vector table, reset, main(), interrupt handlers,
#                                     operator delete (no heap)
#   hal_stm32f4_runtime_bare          for a real board
#   hal_stm32f4_runtime_semihosting   for QEMU / a debug probe (stdio, exit status)
#
# rig_board_image(<target> [SEMIHOSTING] [SENSOR_BUS_ON_CAN] [STACK_BYTES n]
#                 [HEAP_BYTES n] [FRAME_BUFFER_BYTES n])
#   turns an executable that defines firmware_main() into a board image
#   (creating the executable if it does not exist yet; link the library that
#   defines firmware_main to it afterwards):
#   links the port, the startup code and stm32f407vg.ld; writes <name>.elf
#   (".elf" is appended unless the target name already ends in it),
#   <name>.bin and <name>.map into the runtime output folder (build-arm/bin/);
#   after each build prints flash and RAM use against 1 MiB / 192 KiB.
#   Defaults: STACK_BYTES 8192, HEAP_BYTES 0 (4096 with SEMIHOSTING, for
#   stdio), FRAME_BUFFER_BYTES 0 (the camera needs >= 2 frames, e.g. 76800
#   for two 160x120 YUV422 frames). CCM_BSS_FROM <ld file patterns...> moves
#   the .bss of matching input files into CCM, e.g. "*firmware_main.cpp.obj"
#   or "*liblgmd.a:*". SENSOR_BUS_ON_CAN: the hardware-in-the-loop main()
#   (entry/main_hil.cpp): the firmware's I2C, SPI and radio pins become
#   sensor-bus transactions on CAN1 and its PWM writes are reported there.
#   See docs/board.md.
file(GLOB _stm32f4_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hal_stm32f4 STATIC ${_stm32f4_sources})
target_include_directories(hal_stm32f4 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hal_stm32f4 PUBLIC hal)
rig_firmware_flags(hal_stm32f4)

# Object libraries: their objects go into every image whole (the vector table
# and the handlers are reached from nowhere but the hardware).
add_library(hal_stm32f4_entry OBJECT
  ${CMAKE_CURRENT_SOURCE_DIR}/entry/startup.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/entry/interrupts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/entry/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/entry/no_heap.cpp)
target_link_libraries(hal_stm32f4_entry PUBLIC hal_stm32f4)
rig_firmware_flags(hal_stm32f4_entry)
# The same entry with the hardware-in-the-loop main(): the firmware's sensor
# buses on CAN1 (hal/sensor_bus_can), for rig_board_image(... SENSOR_BUS_ON_CAN).
add_library(hal_stm32f4_entry_hil OBJECT
  ${CMAKE_CURRENT_SOURCE_DIR}/entry/startup.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/entry/interrupts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/entry/main_hil.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/entry/no_heap.cpp)
target_link_libraries(hal_stm32f4_entry_hil PUBLIC hal_stm32f4 hal_sensor_bus_can)
rig_firmware_flags(hal_stm32f4_entry_hil)

foreach(_runtime bare semihosting)
  add_library(hal_stm32f4_runtime_${_runtime} OBJECT
    ${CMAKE_CURRENT_SOURCE_DIR}/runtime/${_runtime}.cpp)
  target_link_libraries(hal_stm32f4_runtime_${_runtime} PUBLIC hal_stm32f4)
  rig_firmware_flags(hal_stm32f4_runtime_${_runtime})
endforeach()

set(RIG_STM32F4_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/stm32f407vg.ld
    CACHE INTERNAL "Linker script of the STM32F407VG board images")
set(RIG_STM32F4_IMAGE_USAGE ${CMAKE_CURRENT_SOURCE_DIR}/tools/image-usage.sh
    CACHE INTERNAL "Prints a board image's flash and RAM use")

function(rig_board_image target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SEMIHOSTING;SENSOR_BUS_ON_CAN"
                        "STACK_BYTES;HEAP_BYTES;FRAME_BUFFER_BYTES" "CCM_BSS_FROM")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rig_board_image(${target}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(TARGET ${target})
    get_target_property(_type ${target} TYPE)
    if(NOT _type STREQUAL "EXECUTABLE")
      message(FATAL_ERROR "rig_board_image(${target}): is a ${_type}, not an executable")
    endif()
  endif()
  if(NOT DEFINED arg_STACK_BYTES)
    set(arg_STACK_BYTES 8192)
  endif()
  if(NOT DEFINED arg_HEAP_BYTES)
    if(arg_SEMIHOSTING)
      set(arg_HEAP_BYTES 4096)
    else()
      set(arg_HEAP_BYTES 0)
    endif()
  endif()
  if(NOT DEFINED arg_FRAME_BUFFER_BYTES)
    set(arg_FRAME_BUFFER_BYTES 0)
  endif()
  foreach(_n STACK_BYTES HEAP_BYTES FRAME_BUFFER_BYTES)
    if(NOT arg_${_n} MATCHES "^[0-9]+$")
      message(FATAL_ERROR "rig_board_image(${target}): ${_n} must be a byte count, got '${arg_${_n}}'")
    endif()
  endforeach()

  if(arg_SEMIHOSTING)
    set(_runtime hal_stm32f4_runtime_semihosting)
    set(_specs --specs=rdimon.specs)
  else()
    set(_runtime hal_stm32f4_runtime_bare)
    set(_specs --specs=nosys.specs)
  endif()
  # The port's objects are sources of the image, so that an image may also be
  # created here with nothing but libraries (firmware_main in a static library).
  set(_entry hal_stm32f4_entry)
  if(arg_SENSOR_BUS_ON_CAN)
    set(_entry hal_stm32f4_entry_hil)
  endif()
  set(_port_objects $<TARGET_OBJECTS:${_entry}> $<TARGET_OBJECTS:${_runtime}>)
  if(TARGET ${target})
    target_sources(${target} PRIVATE ${_port_objects})
  else()
    add_executable(${target} ${_port_objects})
  endif()
  string(REGEX REPLACE "\\.elf$" "" _name ${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${_name} SUFFIX ".elf")

  # Zeroed state of the named input files goes to the 64 KiB CCM (CPU only,
  # never a DMA target), leaving SRAM to the frame buffers.
  set(_ld_dir ${CMAKE_CURRENT_BINARY_DIR}/${_name}.ld)
  set(_ccm_inputs "/* rig_board_image(${target} CCM_BSS_FROM ...) */\n")
  foreach(_pattern IN LISTS arg_CCM_BSS_FROM)
    if(_pattern MATCHES "[() ;]")
      message(FATAL_ERROR "rig_board_image(${target}): CCM_BSS_FROM '${_pattern}' is not a file pattern")
    endif()
    string(APPEND _ccm_inputs "${_pattern}(.bss .bss.* COMMON)\n")
  endforeach()
  file(CONFIGURE OUTPUT ${_ld_dir}/rig_ccm_inputs.ld CONTENT "${_ccm_inputs}")
  target_link_libraries(${target} PRIVATE hal_stm32f4)
  if(arg_SENSOR_BUS_ON_CAN)
    target_link_libraries(${target} PRIVATE hal_sensor_bus_can)
  endif()
  target_link_options(${target} PRIVATE
    -L${_ld_dir} -T${RIG_STM32F4_LINKER_SCRIPT} -nostartfiles ${_specs}
    -Wl,--defsym=RIG_STACK_BYTES=${arg_STACK_BYTES}
    -Wl,--defsym=RIG_HEAP_BYTES=${arg_HEAP_BYTES}
    -Wl,--defsym=RIG_FRAME_BUFFER_BYTES=${arg_FRAME_BUFFER_BYTES}
    -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${_name}.map)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${RIG_STM32F4_LINKER_SCRIPT}
                                                      ${_ld_dir}/rig_ccm_inputs.ld)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${target}>
            $<TARGET_FILE_DIR:${target}>/${_name}.bin
    COMMAND sh ${RIG_STM32F4_IMAGE_USAGE} --objdump ${CMAKE_OBJDUMP} --header
            $<TARGET_FILE:${target}>
    VERBATIM)
  # scripts/board-size.sh finds every image here.
  file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/board-images/${target}.txt
       CONTENT "$<TARGET_FILE:${target}>\n")
endfunction()

# The QEMU smoke firmware lives with the board tests (tests/ is host-only).
add_subdirectory(${CMAKE_SOURCE_DIR}/tests/board ${CMAKE_BINARY_DIR}/tests/board)
