# Command-line tests: they need no Qt, so they also prove the core-only build.
set(cli_script ${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.sh)
foreach(t layout check_ok check_errors check_malformed check_profile test_json test_paired test_controller replay learn_run learn_kill_resume learn_interrupt reference_learn bad_experiment bench expectations polish distill)
  add_test(NAME cli_${t} COMMAND bash ${cli_script} ${t} $<TARGET_FILE:samuel> ${SAMUEL_RESOURCE_DIR})
  set_tests_properties(cli_${t} PROPERTIES ENVIRONMENT "SAMUEL_RESOURCES=${SAMUEL_RESOURCE_DIR}")
endforeach()

# samuel sweep: bad plans, resume after a kill, and the same files under mpirun as without.
set(sweep_script ${CMAKE_CURRENT_SOURCE_DIR}/sweep_tests.sh)
set(sweep_tests bad_plans kill_resume changed_plan)
find_program(SAMUEL_MPIRUN mpirun)
# Under sanitizers Open MPI's own allocations would be reported; its test runs elsewhere.
if(MPI_CXX_FOUND AND SAMUEL_MPIRUN AND NOT SAMUEL_SANITIZE)
  list(APPEND sweep_tests mpi_same)
endif()
foreach(t ${sweep_tests})
  add_test(NAME sweep_${t} COMMAND bash ${sweep_script} ${t} $<TARGET_FILE:samuel> ${SAMUEL_RESOURCE_DIR})
  set_tests_properties(sweep_${t} PROPERTIES ENVIRONMENT "SAMUEL_RESOURCES=${SAMUEL_RESOURCE_DIR}"
                       TIMEOUT 600)
endforeach()

# samuel learn --mpi: the same files on 1, 2 and 3 ranks as threaded, after a killed job's
# resume, and one rank's error ends the job.
if(MPI_CXX_FOUND AND SAMUEL_MPIRUN AND NOT SAMUEL_SANITIZE)
  foreach(t same kill_resume error)
    add_test(NAME learn_mpi_${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/learn_mpi_tests.sh ${t}
                                         $<TARGET_FILE:samuel> ${SAMUEL_RESOURCE_DIR})
    set_tests_properties(learn_mpi_${t} PROPERTIES ENVIRONMENT "SAMUEL_RESOURCES=${SAMUEL_RESOURCE_DIR}"
                         TIMEOUT 600)
  endforeach()
endif()
