# lgmd-rig's command line on bad input (a script over the built binary).
if(TARGET lgmd-rig AND TARGET fc-firmware AND TARGET lgmd-detector)
  add_test(NAME cli.bad_input
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:lgmd-rig>
                   ${PROJECT_SOURCE_DIR}/fixtures ${CMAKE_CURRENT_BINARY_DIR}/cli)
  set_tests_properties(cli.bad_input PROPERTIES LABELS trial TIMEOUT 300)
endif()
