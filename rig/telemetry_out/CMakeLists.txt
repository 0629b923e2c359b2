# rig_telemetry_out: the ground station's telemetry, live, as MAVLink v2 on
# UDP to 127.0.0.1 (QGroundControl, MAVProxy). The frames are protocols/
# mavlink.hpp's; this part converts the rig's ENU / FLU to NED / FRD and
# sends them. Also the rows of the trial's ground_station.csv (telemetry_csv).
add_library(rig_telemetry_out STATIC src/enu_to_ned.cpp src/udp_sender.cpp src/mavlink_stream.cpp
  src/telemetry_csv.cpp)
target_include_directories(rig_telemetry_out PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rig_telemetry_out PUBLIC protocols)
rig_warnings(rig_telemetry_out)
