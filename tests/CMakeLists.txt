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
feedsim_add_test(contact_material_test SOURCES contact_material_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(contact_material_test PRIVATE PkgConfig::BULLET)
feedsim_add_test(food_test SOURCES food_test.cpp)
feedsim_add_test(world_log_test SOURCES world_log_test.cpp)
feedsim_add_test(urdf_test SOURCES urdf_test.cpp)
feedsim_add_test(urdf_limits_test SOURCES urdf_limits_test.cpp)
feedsim_add_test(trajectory_test SOURCES trajectory_test.cpp)
feedsim_add_test(plot_test SOURCES plot_test.cpp)
add_dependencies(plot_test feedsim)
feedsim_add_test(motion_test SOURCES motion_test.cpp)
add_dependencies(motion_test feedsim)
feedsim_add_test(lua_sandbox_test SOURCES lua_sandbox_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(lua_sandbox_test PRIVATE PkgConfig::LUA)
feedsim_add_test(keys_test SOURCES keys_test.cpp)
feedsim_add_test(circle_fit_test SOURCES circle_fit_test.cpp)
feedsim_add_test(profile_test SOURCES profile_test.cpp)
feedsim_add_test(sha256_test SOURCES sha256_test.cpp)
feedsim_add_test(arm_bindings_test SOURCES arm_bindings_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(arm_bindings_test PRIVATE PkgConfig::LUA)
feedsim_add_test(session_test SOURCES session_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(session_test PRIVATE PkgConfig::LUA)
add_dependencies(session_test feedsim)
feedsim_add_test(viewer_core_test SOURCES viewer_core_test.cpp)
target_link_libraries(viewer_core_test PRIVATE feedsim_viewer_core)
# The viewer's window and pictures, under xvfb-run (Xvfb and Mesa's software OpenGL); only in a
# build with the viewer.
if(FEEDSIM_HAVE_VIEWER)
  find_package(PNG REQUIRED)
  feedsim_add_test(viewer_render_test SOURCES viewer_render_test.cpp)
  target_link_libraries(viewer_render_test PRIVATE PNG::PNG)
  add_dependencies(viewer_render_test feedsim)
endif()
feedsim_add_test(run_outputs_test SOURCES run_outputs_test.cpp)
add_dependencies(run_outputs_test feedsim)
feedsim_add_test(scenario_input_test SOURCES scenario_input_test.cpp)
add_dependencies(scenario_input_test feedsim)
feedsim_add_test(fuzz_regressions_test SOURCES fuzz_regressions_test.cpp fuzz/fuzz_targets.cpp
                 INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(fuzz_regressions_test PRIVATE PkgConfig::LUA)
feedsim_add_test(bench_test SOURCES bench_test.cpp)
target_link_libraries(bench_test PRIVATE feedsim_benchkit)
add_dependencies(bench_test feedsim)
feedsim_add_test(sweep_test SOURCES sweep_test.cpp)
add_dependencies(sweep_test feedsim)

# Scenario tests: every scripts/scenarios/*.lua is a simulated user whose asserts must hold
# (`feedsim run` exits non-zero on any Lua error, with file:line).
file(GLOB FEEDSIM_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/scenarios/*.lua)
foreach(scenario ${FEEDSIM_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME Scenario.${name} COMMAND $<TARGET_FILE:feedsim> run ${scenario} --quiet WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
# The default meal (issue 5's acceptance: ≤ 10 % left, ≥ 80 % of bites deliver, < 5 % spilled,
# no safety stop, no arm–head contact) simulates ~28 minutes of eating: about 10 minutes of wall
# time on one core. Scheduled first (COST) so the other tests run beside it under `ctest -j`.
set_tests_properties(Scenario.default_meal PROPERTIES COST 100000 TIMEOUT 2700)
feedsim_add_test(docs_examples_test SOURCES docs_examples_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(docs_examples_test PRIVATE PkgConfig::LUA)
add_dependencies(docs_examples_test feedsim)

# Collision regression scenarios (tests/collisions/*.lua): expectations on contacts and safety
# stops (expect.*) must hold, and the contact summary must match its golden file
# (tests/collisions/golden/NAME.golden, regenerated by `make goldens`); `feedsim run` exits
# non-zero otherwise.
file(GLOB FEEDSIM_COLLISIONS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/collisions/*.lua)
foreach(scenario ${FEEDSIM_COLLISIONS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME Collision.${name}
           COMMAND $<TARGET_FILE:feedsim> run ${scenario} --quiet --golden ${PROJECT_SOURCE_DIR}/tests/collisions/golden/${name}.golden
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
