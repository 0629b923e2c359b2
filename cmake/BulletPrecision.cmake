# Bullet, in exactly one precision for the whole tree.
#
# Debian ships a float and a double build of Bullet side by side. Mixing them
# (a double-built object file including a float-built header's layout) corrupts
# memory silently, so this file is the only place that chooses: every target
# that includes a Bullet header links rig_bullet and gets both the libraries
# and BT_USE_DOUBLE_PRECISION from it. Double is chosen because the rig
# integrates a small vehicle (0.33 m) in a 10 m arena at 1 kHz for minutes:
# float positions lose ~1 um resolution at 10 m, which shows up as jitter in
# the emulated optic flow.
find_package(Bullet CONFIG REQUIRED NAMES Bullet-float64 Bullet
             CONFIGS BulletConfig-float64.cmake)
if(NOT BULLET_DEFINITIONS MATCHES "BT_USE_DOUBLE_PRECISION")
  message(FATAL_ERROR "Found Bullet at ${Bullet_DIR} but not its double build "
                      "(BulletConfig-float64.cmake); install libbullet-dev.")
endif()

set(_bullet_includes "")
foreach(_inc IN LISTS BULLET_INCLUDE_DIRS)
  if(IS_ABSOLUTE "${_inc}")
    list(APPEND _bullet_includes "${_inc}")
  else()
    list(APPEND _bullet_includes "${BULLET_ROOT_DIR}/${_inc}")
  endif()
endforeach()
set(_bullet_libs "")
foreach(_lib LinearMath-float64 BulletCollision-float64 BulletDynamics-float64)
  find_library(_bullet_lib_${_lib} NAMES ${_lib}
               HINTS "${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}" REQUIRED)
  list(APPEND _bullet_libs ${_bullet_lib_${_lib}})
endforeach()

add_library(rig_bullet INTERFACE)
target_include_directories(rig_bullet SYSTEM INTERFACE ${_bullet_includes})
target_compile_definitions(rig_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
# Order matters for static linking: dynamics before collision before math.
list(REVERSE _bullet_libs)
target_link_libraries(rig_bullet INTERFACE ${_bullet_libs})
