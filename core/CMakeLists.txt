# The physics of one run. Box2D only: no MPI, no HDF5.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_core STATIC ${CORE_SOURCES})
target_include_directories(stickslip_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(stickslip_core PUBLIC box2d::box2d)
