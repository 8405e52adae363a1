# The only place that talks MPI and HDF5: sweeps, the scheduler, the archive, the CLI.
file(GLOB CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(REMOVE_ITEM CAMPAIGN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
add_custom_target(stickslip_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/git_commit.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_commit.h)
add_library(stickslip_campaign STATIC ${CAMPAIGN_SOURCES})
add_dependencies(stickslip_campaign stickslip_git_commit)
target_include_directories(stickslip_campaign PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS}
  PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(stickslip_campaign PUBLIC stickslip_core stickslip_analysis
  MPI::MPI_CXX ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(stickslip_campaign PRIVATE
  STICKSLIP_VERSION="${PROJECT_VERSION}"
  STICKSLIP_BOX2D_VERSION="${box2d_VERSION}")

add_executable(stickslip app/main.cpp)
target_link_libraries(stickslip PRIVATE stickslip_campaign)
set_target_properties(stickslip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
