# Pure functions of a run's time series.
file(GLOB ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_analysis STATIC ${ANALYSIS_SOURCES})
target_include_directories(stickslip_analysis PUBLIC ${CMAKE_SOURCE_DIR})
