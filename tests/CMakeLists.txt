# One GoogleTest executable per module; a test file's prefix says which module it tests.
include(GoogleTest)

function(stickslip_test_module name libs)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}_*_test.cpp)
  if(sources)
    add_executable(${name}_tests ${sources})
    target_link_libraries(${name}_tests PRIVATE ${libs} GTest::gtest_main)
    target_compile_definitions(${name}_tests PRIVATE
      STICKSLIP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" STICKSLIP_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

stickslip_test_module(core stickslip_core)
stickslip_test_module(analysis stickslip_analysis)
stickslip_test_module(campaign stickslip_campaign)

# End-to-end tests of the command line and the figures, as a user runs them.
add_test(NAME cli_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_run_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(cli_run PROPERTIES TIMEOUT 600)

# The Python tools (analysis/stickslip_plots) under pytest with Debian's python3: unit tests of
# the readers and statistics, and each command end to end through its launcher.
set(pytest /usr/bin/python3 -m pytest -q -p no:cacheprovider)
add_test(NAME python_unit COMMAND ${pytest} -m "not integration" ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_unit PROPERTIES TIMEOUT 120 LABELS unit)
add_test(NAME figures COMMAND ${pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_figures.py)
add_test(NAME method_chart COMMAND ${pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_method_chart.py)
add_test(NAME movie COMMAND ${pytest} -m integration ${CMAKE_CURRENT_SOURCE_DIR}/test_movie.py)
add_test(NAME validation COMMAND ${pytest} -m integration ${CMAKE_CURRENT_SOURCE_DIR}/test_validation.py)
set_tests_properties(movie PROPERTIES ENVIRONMENT STICKSLIP_BINARY=$<TARGET_FILE:stickslip>)
set_tests_properties(figures method_chart movie validation PROPERTIES TIMEOUT 600 LABELS integration)

# Integration tests of campaigns under mpirun (3 ranks oversubscribed on 2 cores) and a real
# one-node Slurm cluster. Timing-dependent, so they run alone.
add_test(NAME campaign COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.sh $<TARGET_FILE:stickslip>)
add_test(NAME campaign_kill_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_kill_resume_test.sh $<TARGET_FILE:stickslip>)
add_test(NAME slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(campaign campaign_kill_resume slurm PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE LABELS "integration;mpi")
