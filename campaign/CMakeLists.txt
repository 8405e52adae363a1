# Sweeps, the scheduler, the archive and the CLI, in four parts. Each part is a library that owns
# one dependency and links it PRIVATE, so a file of another part that includes it fails to build
# (tests/CMakeLists.txt checks that):
#   spec   jobs, sweeps and analysis settings as JSON (nlohmann, in the headers: PUBLIC)
#   store  the archive, run files, checkpoints, locks: the only part that sees HDF5
#   exec   the master loop, its transports, one job's execution: the only part that sees MPI
#   app    the commands, progress and the log (spdlog); main.cpp adds the CLI (CLI11)
function(stickslip_part name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
  add_library(stickslip_${name} STATIC ${sources})
  target_include_directories(stickslip_${name} PUBLIC ${CMAKE_SOURCE_DIR})
endfunction()

stickslip_part(spec)
target_link_libraries(stickslip_spec PUBLIC stickslip_core stickslip_analysis nlohmann_json::nlohmann_json)

add_custom_target(stickslip_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/git_commit.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_commit.h)
stickslip_part(store)
add_dependencies(stickslip_store stickslip_git_commit)
target_include_directories(stickslip_store PRIVATE ${HDF5_INCLUDE_DIRS} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(stickslip_store PUBLIC stickslip_spec PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(stickslip_store PRIVATE
  STICKSLIP_VERSION="${PROJECT_VERSION}"
  STICKSLIP_BOX2D_VERSION="${box2d_VERSION}")

stickslip_part(exec)
target_link_libraries(stickslip_exec PUBLIC stickslip_store PRIVATE MPI::MPI_CXX)

stickslip_part(app)
target_link_libraries(stickslip_app PUBLIC stickslip_exec PRIVATE spdlog::spdlog)

add_executable(stickslip app/main.cpp)
target_link_libraries(stickslip PRIVATE stickslip_app CLI11::CLI11)
set_target_properties(stickslip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# cmake --install BUILD --prefix P gives P/bin/stickslip (it links the system's shared libraries).
install(TARGETS stickslip RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
