# rig_links: the pure, deterministic model of the USART links the rig relays
# (baud timing, latency, seeded fault injection, per-link log). No I/O here:
# rig/process owns the PTYs, the trial loop moves bytes through this model.
file(GLOB _links_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rig_links STATIC ${_links_sources})
target_include_directories(rig_links PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rig_links PUBLIC protocols)
rig_warnings(rig_links)
