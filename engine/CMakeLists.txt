# The feedsim engine: one static library per layer, feedsim_<layer> (feedsim::<layer> when
# installed), built from the engine layers of engine/layers.txt and linked only to the layers that
# each `uses`; feedsim_engine (feedsim::engine) is all of them. Public headers:
# engine/include/feedsim/; each layer's internals in engine/src/<layer>/.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/layers.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/layers.txt _layer_lines REGEX "^layer ")

# The CMake targets of the libraries layers.txt names (posix needs none). Only Eigen is public: no
# public header includes Bullet, urdfdom, TinyXML, assimp or Lua.
set(_target_eigen Eigen3::Eigen)
set(_target_bullet PkgConfig::BULLET)
set(_target_assimp assimp::assimp)
set(_target_urdfdom PkgConfig::URDFDOM)
set(_target_tinyxml PkgConfig::TINYXML)
set(_target_console_bridge PkgConfig::URDFDOM)  # console_bridge comes with urdfdom's pkg-config
set(_target_lua PkgConfig::LUA)
set(_target_posix "")

set(FEEDSIM_ENGINE_LAYERS "")
foreach(_line IN LISTS _layer_lines)
  separate_arguments(_parts UNIX_COMMAND "${_line}")
  list(GET _parts 1 _name)
  set(_folders "")
  set(_uses "")
  set(_third "")
  foreach(_part IN LISTS _parts)
    if(_part MATCHES "^folders=(.*)")
      string(REPLACE "," ";" _folders "${CMAKE_MATCH_1}")
    elseif(_part MATCHES "^uses=(.*)")
      string(REPLACE "," ";" _uses "${CMAKE_MATCH_1}")
    elseif(_part MATCHES "^third_party=(.*)")
      string(REPLACE "," ";" _third "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  list(GET _folders 0 _first)
  if(NOT _first MATCHES "^engine/src/")
    continue()  # a layer above the engine: its own CMakeLists.txt builds it
  endif()
  set(_sources "")
  foreach(_folder IN LISTS _folders)
    file(GLOB _found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${_folder}/*.cpp)
    list(APPEND _sources ${_found})
  endforeach()
  set(_target feedsim_${_name})
  add_library(${_target} STATIC ${_sources})
  add_library(feedsim::${_name} ALIAS ${_target})
  set_target_properties(${_target} PROPERTIES EXPORT_NAME ${_name})
  target_include_directories(${_target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  foreach(_use IN LISTS _uses)
    if(NOT TARGET feedsim_${_use})
      message(FATAL_ERROR "engine/layers.txt: layer ${_name} uses '${_use}', which is not an engine layer declared above it")
    endif()
    target_link_libraries(${_target} PUBLIC feedsim_${_use})
  endforeach()
  foreach(_lib IN LISTS _third)
    string(REGEX REPLACE "@.*" "" _lib "${_lib}")
    if(NOT DEFINED _target_${_lib})
      message(FATAL_ERROR "engine/layers.txt: layer ${_name}: no CMake target known for the library '${_lib}'")
    endif()
    if(_lib STREQUAL "eigen")
      target_link_libraries(${_target} PUBLIC ${_target_eigen})
    elseif(_target_${_lib})
      target_link_libraries(${_target} PRIVATE ${_target_${_lib}})
    endif()
  endforeach()
  list(APPEND FEEDSIM_ENGINE_LAYERS ${_target})
endforeach()

add_library(feedsim_engine INTERFACE)
add_library(feedsim::engine ALIAS feedsim_engine)
set_target_properties(feedsim_engine PROPERTIES EXPORT_NAME engine)
target_link_libraries(feedsim_engine INTERFACE ${FEEDSIM_ENGINE_LAYERS})
set(FEEDSIM_ENGINE_LAYERS ${FEEDSIM_ENGINE_LAYERS} PARENT_SCOPE)

# Third-party headers are SYSTEM so that -Wall -Wextra stays about our own code.
get_target_property(_bullet_inc PkgConfig::BULLET INTERFACE_INCLUDE_DIRECTORIES)
set_target_properties(PkgConfig::BULLET PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_bullet_inc}")
# Scripts and assets are found at run time through dataDir() (data_dir.hpp), not a compiled-in path.
