# The physics of one run. Box2D only: no MPI, no HDF5. Box2D is linked PRIVATE: the headers a
# caller includes (run.h, simulation.h, scene.h, ...) name Box2D's classes only by forward
# declaration, so code outside core/ never compiles against box2d.h (tests/dependency_fence.py).
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/box2d_timers.cpp)
add_library(stickslip_core STATIC ${CORE_SOURCES})
target_include_directories(stickslip_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(stickslip_core PRIVATE box2d::box2d)
set_property(TARGET stickslip_core PROPERTY STICKSLIP_OWNS box2d)
# Linked into each executable that links the core, where it must be to interpose on libbox2d's
# b2Timer (box2d_timers.cpp says why); a static library member would never be pulled. Compiled
# once, as core's own object, and handed to each executable through the core's link interface.
add_library(stickslip_box2d_timers OBJECT box2d_timers.cpp)
target_link_libraries(stickslip_box2d_timers PRIVATE box2d::box2d)
set_property(TARGET stickslip_box2d_timers PROPERTY STICKSLIP_OWNS box2d)
target_link_libraries(stickslip_core INTERFACE $<TARGET_OBJECTS:stickslip_box2d_timers>)
# $<TARGET_OBJECTS> in a link interface adds no build order: without this, `make stickslip` in a
# fresh build folder asks for the object before anything has compiled it.
add_dependencies(stickslip_core stickslip_box2d_timers)
