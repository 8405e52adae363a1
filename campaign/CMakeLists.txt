# Sweeps, the scheduler, the archive and the CLI, in seven parts and the MPI transport. Each
# library owns at most one dependency and links it PRIVATE; STICKSLIP_OWNS names it for the
# dependency fence (tests/dependency_fence.py), which fails when a target's code touches the
# headers of a dependency it does not own, whatever the include path:
#   spec           jobs, sweeps and analysis settings as JSON (nlohmann-json). Its public headers
#                  take and give structs and text; json_values.h and json_text.h are its own
#   durable        files whole or absent (atomic_file), the campaign's lock, storage errors
#   h5             the HDF5 wrapper, the whole-file check and content digests: the only part that
#                  sees HDF5
#   format         the files' layouts: run files, checkpoints, the point table, the format
#                  version, slim copies, state digests, build info; a stored run analysed again
#   store          the run store, the archive built from it, run reuse
#   exec           the master loop, the in-process transport, one job's execution, re-analysis
#                  of stored files
#   mpi_transport  exec/mpi_transport.cpp: the only file that sees MPI
#   app            the commands, progress and the log (spdlog); main.cpp, the executable,
#                  adds the CLI (CLI11)
function(stickslip_part name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/exec/mpi_transport.cpp)
  add_library(stickslip_${name} STATIC ${sources})
  target_include_directories(stickslip_${name} PUBLIC ${CMAKE_SOURCE_DIR})
endfunction()

stickslip_part(spec)
target_link_libraries(stickslip_spec PUBLIC stickslip_core stickslip_analysis PRIVATE nlohmann_json::nlohmann_json)
set_property(TARGET stickslip_spec PROPERTY STICKSLIP_OWNS nlohmann)

add_custom_target(stickslip_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/git_commit.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_commit.h)
stickslip_part(durable)

stickslip_part(h5)
target_include_directories(stickslip_h5 PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(stickslip_h5 PRIVATE stickslip_durable ${HDF5_C_LIBRARIES})
set_property(TARGET stickslip_h5 PROPERTY STICKSLIP_OWNS hdf5)

stickslip_part(format)
add_dependencies(stickslip_format stickslip_git_commit)
target_include_directories(stickslip_format PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(stickslip_format PUBLIC stickslip_spec stickslip_h5 stickslip_durable)
target_compile_definitions(stickslip_format PRIVATE
  STICKSLIP_VERSION="${PROJECT_VERSION}"
  STICKSLIP_BOX2D_VERSION="${box2d_VERSION}")

stickslip_part(store)
target_link_libraries(stickslip_store PUBLIC stickslip_format)

stickslip_part(exec)
target_link_libraries(stickslip_exec PUBLIC stickslip_store)

add_library(stickslip_mpi_transport STATIC exec/mpi_transport.cpp)
target_include_directories(stickslip_mpi_transport PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(stickslip_mpi_transport PRIVATE MPI::MPI_CXX)
set_property(TARGET stickslip_mpi_transport PROPERTY STICKSLIP_OWNS mpi)

stickslip_part(app)
target_link_libraries(stickslip_app PUBLIC stickslip_exec stickslip_mpi_transport PRIVATE spdlog::spdlog)
set_property(TARGET stickslip_app PROPERTY STICKSLIP_OWNS spdlog)

add_executable(stickslip app/main.cpp)
target_link_libraries(stickslip PRIVATE stickslip_app CLI11::CLI11)
set_property(TARGET stickslip PROPERTY STICKSLIP_OWNS cli11)
set_target_properties(stickslip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# cmake --install BUILD --prefix P gives P/bin/stickslip (it links the system's shared libraries).
install(TARGETS stickslip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
