# Pure functions of a run's time series.
file(GLOB ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stickslip_analysis STATIC ${ANALYSIS_SOURCES})
target_include_directories(stickslip_analysis PUBLIC ${CMAKE_SOURCE_DIR})

# The Python tools: the package and its launchers under share/stickslip/analysis (a launcher
# finds the package beside itself), each launcher linked from bin as stickslip-<name>.
set(STICKSLIP_PYTHON_DIR ${CMAKE_INSTALL_DATADIR}/stickslip/analysis)
install(DIRECTORY stickslip_plots DESTINATION ${STICKSLIP_PYTHON_DIR} PATTERN __pycache__ EXCLUDE)
install(FILES python_for_plots.sh DESTINATION ${STICKSLIP_PYTHON_DIR})
foreach(tool figures method_chart movie validation)
  install(PROGRAMS ${tool} DESTINATION ${STICKSLIP_PYTHON_DIR})
  string(REPLACE "_" "-" command stickslip-${tool})
  install(CODE "
    file(MAKE_DIRECTORY \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
    file(CREATE_LINK \"../${STICKSLIP_PYTHON_DIR}/${tool}\"
         \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/${command}\" SYMBOLIC)")
endforeach()
