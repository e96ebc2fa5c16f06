# @brief The bad-input sweep (issue 22): hundreds of bad invocations of every subcommand, each
# under a timeout; fails on any crash, hang, clobbered output or wrong exit code/message.
set(_sweep_sim "")
if(TARGET wifixr_simulator)
  set(_sweep_sim ${WIFIXR_SIMULATOR_MANIFEST})
endif()
add_test(NAME cli.bad_inputs_sweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.sh $<TARGET_FILE:wifixr> ${WIFIXR_TEST_OUTPUT_DIR}/bad_inputs_sweep
          ${_sweep_sim})
set_tests_properties(cli.bad_inputs_sweep PROPERTIES LABELS "cli" TIMEOUT 900 COST 100)  # the longest: first
