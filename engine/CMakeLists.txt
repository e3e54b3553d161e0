# The feedsim engine library. Public headers: engine/include/feedsim/; internals in engine/src/.
file(GLOB_RECURSE FEEDSIM_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(feedsim_engine STATIC ${FEEDSIM_ENGINE_SOURCES})
add_library(feedsim::engine ALIAS feedsim_engine)
# Installed as feedsim::engine (cmake/FeedsimInstall.cmake).
set_target_properties(feedsim_engine PROPERTIES EXPORT_NAME engine)
target_include_directories(feedsim_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Third-party headers are SYSTEM so that -Wall -Wextra stays about our own code.
# Only Eigen is public: no public header includes Bullet, urdfdom, TinyXML, assimp or Lua.
target_link_libraries(feedsim_engine PUBLIC Eigen3::Eigen
                                     PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM PkgConfig::TINYXML
                                             assimp::assimp PkgConfig::LUA)
get_target_property(_bullet_inc PkgConfig::BULLET INTERFACE_INCLUDE_DIRECTORIES)
set_target_properties(PkgConfig::BULLET PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_bullet_inc}")
# Scripts and assets are found at run time through dataDir() (data_dir.hpp), not a compiled-in path.
