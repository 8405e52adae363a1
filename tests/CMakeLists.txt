# Tiers, as ctest labels (ctest -L unit, -L integration, -L slow; .ci/run runs them all):
#   unit         GoogleTest cases and the dependency fence: seconds in all (ctest -L unit -j2)
#   integration  the command line, the figures, install, campaigns under mpirun: minutes
#   slow         random SIGKILLs with resumes, and a real Slurm job cut by its time limit
# MPI tests say how many ranks they start (PROCESSORS) and run alone (RUN_SERIAL).
#
# One GoogleTest executable per module; a test file's prefix says which module it tests.
include(GoogleTest)

function(stickslip_test_module name libs)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}_*_test.cpp)
  if(sources)
    add_executable(${name}_tests ${sources})
    target_link_libraries(${name}_tests PRIVATE ${libs} GTest::gtest_main)
    target_compile_definitions(${name}_tests PRIVATE
      STICKSLIP_SOURCE_DIR="${CMAKE_SOURCE_DIR}" STICKSLIP_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS unit)
  endif()
endfunction()

# A module's tests may see what the module owns (STICKSLIP_OWNS, checked by dependency_fence).
stickslip_test_module(core stickslip_core)
# Core's tests reach into the Box2D world (a grain's velocity, a contact's manifold).
target_link_libraries(core_tests PRIVATE box2d::box2d)
set_property(TARGET core_tests PROPERTY STICKSLIP_OWNS box2d)
stickslip_test_module(analysis stickslip_analysis)
# Spec's tests write jobs and sweeps as JSON values (campaign/spec/json_values.h).
stickslip_test_module(spec stickslip_spec)
target_link_libraries(spec_tests PRIVATE nlohmann_json::nlohmann_json)
set_property(TARGET spec_tests PROPERTY STICKSLIP_OWNS nlohmann)
stickslip_test_module(campaign stickslip_app)
# Some store tests damage a file as only the HDF5 C API can (a link renamed, say).
target_include_directories(campaign_tests PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(campaign_tests PRIVATE ${HDF5_C_LIBRARIES})
set_property(TARGET campaign_tests PROPERTY STICKSLIP_OWNS hdf5)
# The statistics moved from Python to C++, held against the old Python values frozen as JSON.
stickslip_test_module(statistics stickslip_app)
target_link_libraries(statistics_tests PRIVATE nlohmann_json::nlohmann_json)
set_property(TARGET statistics_tests PROPERTY STICKSLIP_OWNS nlohmann)
# The files the code writes, checked against the layout description (campaign/format/layout.json).
stickslip_test_module(layout stickslip_app)
target_link_libraries(layout_tests PRIVATE nlohmann_json::nlohmann_json)
set_property(TARGET layout_tests PROPERTY STICKSLIP_OWNS nlohmann)

# Release basics: the installed executable runs and names its versions.
add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install PROPERTIES TIMEOUT 300 LABELS integration)

# End-to-end tests of the command line and the figures, as a user runs them.
add_test(NAME cli_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_run_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(cli_run PROPERTIES TIMEOUT 600 LABELS integration)

# The Python tools (analysis/stickslip_plots) under pytest with Debian's python3: unit tests of
# the readers and statistics, and each command end to end through its launcher.
set(pytest /usr/bin/python3 -m pytest -q -p no:cacheprovider)
add_test(NAME python_unit COMMAND ${pytest} -m "not integration" ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_unit PROPERTIES TIMEOUT 120 LABELS unit)
add_test(NAME figures COMMAND ${pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_figures.py)
add_test(NAME method_chart COMMAND ${pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_method_chart.py)
add_test(NAME movie COMMAND ${pytest} -m integration ${CMAKE_CURRENT_SOURCE_DIR}/test_movie.py)
add_test(NAME validation COMMAND ${pytest} -m integration ${CMAKE_CURRENT_SOURCE_DIR}/test_validation.py)
add_test(NAME claims COMMAND ${pytest} -m integration ${CMAKE_CURRENT_SOURCE_DIR}/test_claims.py)
add_test(NAME slim COMMAND ${pytest} -m integration ${CMAKE_CURRENT_SOURCE_DIR}/test_slim.py)
# Every reader checks a file whole with the C++ checker (stickslip check), and slim is the binary's.
set_tests_properties(python_unit figures method_chart movie validation claims slim PROPERTIES
  ENVIRONMENT STICKSLIP_BINARY=$<TARGET_FILE:stickslip>)
# stickslip slim and campaign --reuse on the slim copies committed in the repository.
add_test(NAME slim_reuse COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slim_reuse_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(slim_reuse PROPERTIES TIMEOUT 300 LABELS integration)
set_tests_properties(figures method_chart movie validation claims slim PROPERTIES TIMEOUT 600 LABELS integration)

# Campaigns under mpirun (3 ranks oversubscribed on 2 cores) and a real one-node Slurm cluster
# (2 tasks). Timing-dependent, so they run alone.
add_test(NAME campaign COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.sh $<TARGET_FILE:stickslip>)
add_test(NAME campaign_kill_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_kill_resume_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(campaign campaign_kill_resume PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
set_tests_properties(campaign PROPERTIES PROCESSORS 3 LABELS "integration;mpi")
set_tests_properties(campaign_kill_resume PROPERTIES PROCESSORS 3 LABELS "slow;mpi")

# Faults a long campaign meets (README, "When a campaign meets a fault"): a full disk on tiny tmpfs
# mounts (as root; skipped, saying why, where mounting is not allowed) and a read-only folder.
add_test(NAME full_disk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(full_disk PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE PROCESSORS 3 SKIP_RETURN_CODE 77
                     LABELS "integration;mpi")
# Random mutations of job, sweep and analysis JSON and damage to run files, archives and
# checkpoints: no crash, a message or a promised recovery. Seeded (printed), at most 75 s of cases.
add_test(NAME mutation COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mutation_test.py $<TARGET_FILE:stickslip>)
set_tests_properties(mutation PROPERTIES TIMEOUT 300 LABELS integration)
# The whole-file checker child of a killed process does not spin on as an orphan.
add_test(NAME checker_orphan COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checker_orphan_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(checker_orphan PROPERTIES TIMEOUT 120 LABELS integration)
# A rank SIGKILLed mid-job: Open MPI ends the job naming it; the resume equals the reference.
add_test(NAME lost_rank COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lost_rank_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(lost_rank PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE PROCESSORS 3 LABELS "integration;mpi")
# The soak's short form (tests/soak.sh KILLS runs the long one by hand): one campaign killed,
# every process at once, 8 times, then equal to one never killed.
add_test(NAME soak_short COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/soak.sh $<TARGET_FILE:stickslip> 8)
set_tests_properties(soak_short PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE PROCESSORS 3 LABELS "slow;mpi")
# A checkpoint copied alone into a new campaign folder resumes there, equal to a run never stopped.
add_test(NAME checkpoint_moves COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_moves_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(checkpoint_moves PROPERTIES TIMEOUT 300 LABELS integration)
# status, h5py and the figures on a running campaign's archive; readers holding it open.
add_test(NAME live_readers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_readers_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(live_readers PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE PROCESSORS 3 LABELS "integration;mpi")

# The dependency fence: every object's dependency file (*.o.d) against which dependencies its
# target owns (STICKSLIP_OWNS, set beside each target's links). The rules say where each
# dependency's headers are, from what find_package found: the folder of one of its headers,
# looked up in the include directories it came with.
function(stickslip_header_folder out header)
  find_file(path ${header} PATHS ${ARGN} NO_DEFAULT_PATH NO_CACHE)
  cmake_path(GET path PARENT_PATH folder)
  if(NOT path OR folder IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    # Headers loose in /usr/include cannot be told from anyone else's: such a dependency is unfenced.
    message(WARNING "dependency fence: no folder of its own holds ${header}; it is not fenced")
    set(folder "")
  endif()
  set(${out} "\"${folder}\"" PARENT_SCOPE)
endfunction()
get_target_property(box2d_dirs box2d::box2d INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(nlohmann_dirs nlohmann_json::nlohmann_json INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(cli11_dirs CLI11::CLI11 INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(spdlog_dirs spdlog::spdlog INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(fmt_dirs fmt::fmt INTERFACE_INCLUDE_DIRECTORIES)
stickslip_header_folder(box2d_folder box2d/box2d.h ${box2d_dirs})
stickslip_header_folder(hdf5_folder hdf5.h ${HDF5_INCLUDE_DIRS})
stickslip_header_folder(mpi_folder mpi.h ${MPI_CXX_INCLUDE_DIRS})
stickslip_header_folder(nlohmann_folder nlohmann/json.hpp ${nlohmann_dirs})
stickslip_header_folder(cli11_folder CLI/CLI.hpp ${cli11_dirs})
stickslip_header_folder(spdlog_folder spdlog/spdlog.h ${spdlog_dirs})
stickslip_header_folder(fmt_folder fmt/format.h ${fmt_dirs})  # spdlog's formatting, part of it

set(owners "")
foreach(dir core analysis campaign tests)
  get_property(targets DIRECTORY ${CMAKE_SOURCE_DIR}/${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(owns ${target} STICKSLIP_OWNS)
    if(NOT owns)
      set(owns "")
    endif()
    list(TRANSFORM owns REPLACE "(.+)" "\"\\1\"")
    list(JOIN owns ", " owns)
    list(APPEND owners "\"${target}\": [${owns}]")
  endforeach()
endforeach()
list(JOIN owners ",\n    " owners)
file(WRITE ${CMAKE_BINARY_DIR}/dependency_fence.json "{
  \"source_dir\": \"${CMAKE_SOURCE_DIR}\",
  \"build_dir\": \"${CMAKE_BINARY_DIR}\",
  \"dependencies\": {
    \"box2d\": [${box2d_folder}],
    \"hdf5\": [${hdf5_folder}],
    \"mpi\": [${mpi_folder}],
    \"nlohmann\": [${nlohmann_folder}],
    \"cli11\": [${cli11_folder}],
    \"spdlog\": [${spdlog_folder}, ${fmt_folder}]
  },
  \"owners\": {
    ${owners}
  }
}
")
# Reads the build's dependency files, so it needs a built tree: run ctest after the build.
add_test(NAME dependency_fence COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dependency_fence.py
         ${CMAKE_BINARY_DIR}/dependency_fence.json)
set_tests_properties(dependency_fence PROPERTIES TIMEOUT 60 LABELS unit)
# The fence itself, on made-up trees under this build's rules: it fails on a wrong include of
# each of the six dependencies, naming the target and the dependency, and passes on a clean one.
add_test(NAME dependency_fence_self_test COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/dependency_fence_self_test.py ${CMAKE_BINARY_DIR}/dependency_fence.json)
set_tests_properties(dependency_fence_self_test PROPERTIES TIMEOUT 60 LABELS unit)

# Several hosts on one machine: network namespaces on a bridge of the test's own, with hostnames
# of their own (as root; skipped, saying why, where they cannot be made). An mpirun campaign
# across two hosts equal to a one-host one; a host lost, the master's and a worker's; resumed.
add_test(NAME multi_host COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multi_host_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(multi_host PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE PROCESSORS 4 SKIP_RETURN_CODE 77
                     LABELS "slow;mpi")
# Slurm over two nodes of those hosts (slurmctld on one, a slurmd on each of two others):
# sbatch --nodes 2 cut by its time limit, requeued, resumed on both nodes; where the hosts cannot
# be made, the one-node cluster of tests/slurm_test.sh instead (tests/slurm_cluster_test.sh).
add_test(NAME slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh $<TARGET_FILE:stickslip>)
set_tests_properties(slurm PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE PROCESSORS 2 SKIP_RETURN_CODE 77
                     LABELS "slow;mpi")
# What a cluster's file system needs: one lock through two mounts of a folder, HDF5's locking off,
# and a file system without flock (a shim that makes flock() fail as Lustre without -o flock does).
add_library(flock_unsupported MODULE flock_unsupported.cpp)
add_test(NAME shared_fs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shared_fs_test.sh $<TARGET_FILE:stickslip>
         $<TARGET_FILE:flock_unsupported>)
set_tests_properties(shared_fs PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE PROCESSORS 3 SKIP_RETURN_CODE 77
                     LABELS "slow;mpi")
