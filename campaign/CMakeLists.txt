# The only place that talks MPI and HDF5: sweeps, the scheduler, the archive, the CLI.
file(GLOB CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CAMPAIGN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(stickslip_campaign STATIC ${CAMPAIGN_SOURCES})
target_include_directories(stickslip_campaign PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(stickslip_campaign PUBLIC stickslip_core stickslip_analysis
  MPI::MPI_CXX ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(stickslip_campaign PRIVATE
  STICKSLIP_VERSION="${PROJECT_VERSION}" STICKSLIP_GIT_COMMIT="${STICKSLIP_GIT_COMMIT}"
  STICKSLIP_BOX2D_VERSION="${box2d_VERSION}")

add_executable(stickslip main.cpp)
target_link_libraries(stickslip PRIVATE stickslip_campaign)
set_target_properties(stickslip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
