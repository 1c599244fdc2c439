# Command-line tests: they need no Qt, so they also prove the core-only build.
set(cli_script ${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.sh)
foreach(t layout check_ok check_errors check_malformed check_profile test_json test_paired test_controller replay learn_run learn_kill_resume learn_interrupt reference_learn bad_experiment bench expectations polish)
  add_test(NAME cli_${t} COMMAND bash ${cli_script} ${t} $<TARGET_FILE:samuel> ${SAMUEL_RESOURCE_DIR})
  set_tests_properties(cli_${t} PROPERTIES ENVIRONMENT "SAMUEL_RESOURCES=${SAMUEL_RESOURCE_DIR}")
endforeach()
