# Warning and code-generation flags, applied per target so that third-party
# code (GTest, OpenCV headers) is never held to them.

# Warnings are errors for the project's own code. A sanitizer build turns
# RIG_WERROR off: GCC 12 under -fsanitize=address warns falsely inside the
# standard library (std::regex), and the normal build already holds the code
# to the warnings.
option(RIG_WERROR "Treat the project's warnings as errors" ON)
function(rig_warnings target)
  set(_werror "")
  if(RIG_WERROR)
    set(_werror -Werror)
  endif()
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                              -Wcast-align -Wunused -Woverloaded-virtual ${_werror}>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic -Wshadow ${_werror}>)
endfunction()

# Code that also runs on the board (protocols, lgmd, hal interfaces, both
# firmwares): the host build is held to the board's rules too, so that a
# host-only construct is caught on the host first.
function(rig_firmware_flags target)
  rig_warnings(${target})
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -Wdouble-promotion>)
endfunction()
