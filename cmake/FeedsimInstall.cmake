# `cmake --install build --prefix PREFIX` (docs/architecture.md § Install):
#   PREFIX/bin/feedsim                          the command
#   PREFIX/include/feedsim/*.hpp                the public headers, feedsim.hpp includes them all
#   PREFIX/LIBDIR/libfeedsim_LAYER.a            the engine, one static library per layer (engine/layers.txt)
#   PREFIX/LIBDIR/cmake/feedsim/                find_package(feedsim): the target feedsim::engine (all the
#                                               layers) and feedsim::LAYER for each
#   PREFIX/LIBDIR/pkgconfig/feedsim.pc          pkg-config --static feedsim
#   PREFIX/share/feedsim/                       the data folder: scripts/, assets/, bench/scenarios/,
#                                               tests/collisions/ (found beside bin/ at run time)
# Nothing installed names the source or build tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(FEEDSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/feedsim)
set(FEEDSIM_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/feedsim)

install(TARGETS feedsim_engine ${FEEDSIM_ENGINE_LAYERS} EXPORT feedsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/feedsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT feedsimTargets NAMESPACE feedsim:: DESTINATION ${FEEDSIM_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/feedsimConfig.cmake.in ${CMAKE_BINARY_DIR}/feedsimConfig.cmake
                              INSTALL_DESTINATION ${FEEDSIM_CMAKE_DIR} PATH_VARS FEEDSIM_DATA_DESTINATION)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/feedsimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/feedsimConfig.cmake ${CMAKE_BINARY_DIR}/feedsimConfigVersion.cmake DESTINATION ${FEEDSIM_CMAKE_DIR})

# feedsim.pc finds its prefix from its own folder, so the tree can be moved.
# The layers' libraries, highest first, as a static link wants them.
set(FEEDSIM_PC_LIBS "")
foreach(_layer IN LISTS FEEDSIM_ENGINE_LAYERS)
  string(PREPEND FEEDSIM_PC_LIBS "-l${_layer} ")
endforeach()
string(STRIP "${FEEDSIM_PC_LIBS}" FEEDSIM_PC_LIBS)
file(RELATIVE_PATH FEEDSIM_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${CMAKE_CURRENT_LIST_DIR}/feedsim.pc.in ${CMAKE_BINARY_DIR}/feedsim.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/feedsim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(TARGETS feedsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts ${PROJECT_SOURCE_DIR}/assets DESTINATION ${FEEDSIM_DATA_DESTINATION})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/bench/scenarios DESTINATION ${FEEDSIM_DATA_DESTINATION}/bench)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/collisions DESTINATION ${FEEDSIM_DATA_DESTINATION}/tests)
