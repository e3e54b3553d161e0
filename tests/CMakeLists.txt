# Unit tests (GoogleTest) and command-line tests, all run by CTest (`make test`).
find_package(GTest REQUIRED)
include(GoogleTest)

# feedsim_add_test(NAME SOURCES... [INCLUDES dirs...]): one GoogleTest executable, its tests
# registered individually with CTest; they run with the project root as working directory.
function(feedsim_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;INCLUDES" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_util.cpp)
  target_link_libraries(${name} PRIVATE feedsim_engine GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${T_INCLUDES})
  target_compile_definitions(${name} PRIVATE FEEDSIM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

feedsim_add_test(kinematics_test SOURCES kinematics_test.cpp)
add_dependencies(kinematics_test feedsim)
feedsim_add_test(cli_test SOURCES cli_test.cpp)
add_dependencies(cli_test feedsim)
feedsim_add_test(scene_test SOURCES scene_test.cpp)
add_dependencies(scene_test feedsim feedsim-assetgen)
feedsim_add_test(geom_test SOURCES geom_test.cpp)
feedsim_add_test(plate_test SOURCES plate_test.cpp)
feedsim_add_test(tool_geometry_test SOURCES tool_geometry_test.cpp ${PROJECT_SOURCE_DIR}/tools/assetgen/tool_geometry.cpp
                 INCLUDES ${PROJECT_SOURCE_DIR}/tools/assetgen)
feedsim_add_test(physics_test SOURCES physics_test.cpp)
feedsim_add_test(urdf_test SOURCES urdf_test.cpp)
feedsim_add_test(trajectory_test SOURCES trajectory_test.cpp)
feedsim_add_test(plot_test SOURCES plot_test.cpp)
add_dependencies(plot_test feedsim)
feedsim_add_test(motion_test SOURCES motion_test.cpp)
add_dependencies(motion_test feedsim)
feedsim_add_test(lua_sandbox_test SOURCES lua_sandbox_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(lua_sandbox_test PRIVATE PkgConfig::LUA)
