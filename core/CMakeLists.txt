# The physics of one run. Box2D only: no MPI, no HDF5.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/box2d_timers.cpp)
add_library(stickslip_core STATIC ${CORE_SOURCES})
target_include_directories(stickslip_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(stickslip_core PUBLIC box2d::box2d)
# Compiled into each executable that links the core, where it must be to interpose on
# libbox2d's b2Timer (box2d_timers.cpp says why); a static library member would never be pulled.
target_sources(stickslip_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/box2d_timers.cpp)
