# rig/json: the one JSON writer every JSON output of the rig goes through
# (strings escaped and valid UTF-8, non-finite numbers as null).
add_library(rig_json STATIC src/json_writer.cpp)
target_include_directories(rig_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
rig_warnings(rig_json)
