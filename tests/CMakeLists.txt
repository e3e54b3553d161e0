# Unit tests (GoogleTest) and command-line tests, all run by CTest (`make test`).
find_package(GTest REQUIRED)
include(GoogleTest)

# Every test has one label, its tier (docs/testing.md): `unit` (seconds), `scenario` (scenario
# and collision runs), `meal` (the long ones), `viewer` (under xvfb-run), `install` (the installed
# package). `make check` runs unit and scenario, `make test` all; Labels.EveryTestHasOne fails on a
# test without one of them.
set(FEEDSIM_TEST_LABELS unit scenario meal viewer install)

# The tests' shared helpers (test_util.{hpp,cpp}), compiled once for every test executable.
add_library(feedsim_test_util STATIC ${CMAKE_CURRENT_SOURCE_DIR}/test_util.cpp)
target_link_libraries(feedsim_test_util PUBLIC feedsim_engine GTest::gtest)
target_include_directories(feedsim_test_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(feedsim_test_util PUBLIC FEEDSIM_BIN_DIR="${CMAKE_BINARY_DIR}/bin" FEEDSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# feedsim_add_test(NAME LABEL TIER SOURCES... [INCLUDES dirs...] [LONG Suite.Case...]): one
# GoogleTest executable, its tests registered individually with CTest under label TIER (the LONG
# ones under `meal`); they run with the project root as working directory.
function(feedsim_add_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;INCLUDES;LONG" ${ARGN})
  if(NOT T_LABEL IN_LIST FEEDSIM_TEST_LABELS)
    message(FATAL_ERROR "feedsim_add_test(${name}): LABEL must be one of ${FEEDSIM_TEST_LABELS} (got '${T_LABEL}')")
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE feedsim_test_util feedsim_engine GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${T_INCLUDES})
  if(T_LONG)
    list(JOIN T_LONG ":" long)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${long}"
                         PROPERTIES LABELS ${T_LABEL})
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 TEST_FILTER "${long}"
                         PROPERTIES LABELS meal)
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${T_LABEL})
  endif()
endfunction()

feedsim_add_test(kinematics_test LABEL unit SOURCES kinematics_test.cpp)
add_dependencies(kinematics_test feedsim)
feedsim_add_test(cli_test LABEL unit SOURCES cli_test.cpp)
add_dependencies(cli_test feedsim)
feedsim_add_test(scene_test LABEL unit SOURCES scene_test.cpp)
add_dependencies(scene_test feedsim feedsim-assetgen)
feedsim_add_test(geom_test LABEL unit SOURCES geom_test.cpp)
feedsim_add_test(plate_test LABEL unit SOURCES plate_test.cpp)
feedsim_add_test(tool_geometry_test LABEL unit SOURCES tool_geometry_test.cpp ${PROJECT_SOURCE_DIR}/tools/assetgen/tool_geometry.cpp
                 INCLUDES ${PROJECT_SOURCE_DIR}/tools/assetgen)
feedsim_add_test(physics_test LABEL unit SOURCES physics_test.cpp)
feedsim_add_test(contact_material_test LABEL unit SOURCES contact_material_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(contact_material_test PRIVATE PkgConfig::BULLET)
feedsim_add_test(link_layout_test LABEL unit SOURCES link_layout_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(link_layout_test PRIVATE PkgConfig::BULLET)
feedsim_add_test(body_freeze_test LABEL unit SOURCES body_freeze_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(body_freeze_test PRIVATE PkgConfig::BULLET)
feedsim_add_test(multibody_rows_test LABEL unit SOURCES multibody_rows_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(multibody_rows_test PRIVATE PkgConfig::BULLET)
feedsim_add_test(shapes_test LABEL unit SOURCES shapes_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(shapes_test PRIVATE PkgConfig::BULLET)
feedsim_add_test(group_dispatcher_test LABEL unit SOURCES group_dispatcher_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(group_dispatcher_test PRIVATE PkgConfig::BULLET)
feedsim_add_test(food_test LABEL unit SOURCES food_test.cpp)
feedsim_add_test(world_log_test LABEL unit SOURCES world_log_test.cpp)
feedsim_add_test(urdf_test LABEL unit SOURCES urdf_test.cpp)
feedsim_add_test(child_call_test LABEL unit SOURCES child_call_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
feedsim_add_test(urdf_limits_test LABEL unit SOURCES urdf_limits_test.cpp)
feedsim_add_test(trajectory_test LABEL unit SOURCES trajectory_test.cpp)
feedsim_add_test(plot_test LABEL unit SOURCES plot_test.cpp)
add_dependencies(plot_test feedsim)
feedsim_add_test(plot_kinds_test LABEL unit SOURCES plot_kinds_test.cpp)
add_dependencies(plot_kinds_test feedsim)
feedsim_add_test(joint_path_test LABEL unit SOURCES joint_path_test.cpp)
feedsim_add_test(contact_push_test LABEL unit SOURCES contact_push_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
feedsim_add_test(motion_test LABEL unit SOURCES motion_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
add_dependencies(motion_test feedsim)
feedsim_add_test(lua_sandbox_test LABEL unit SOURCES lua_sandbox_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(lua_sandbox_test PRIVATE PkgConfig::LUA)
feedsim_add_test(keys_test LABEL unit SOURCES keys_test.cpp)
feedsim_add_test(circle_fit_test LABEL unit SOURCES circle_fit_test.cpp)
feedsim_add_test(profile_test LABEL unit SOURCES profile_test.cpp)
feedsim_add_test(sha256_test LABEL unit SOURCES sha256_test.cpp)
feedsim_add_test(data_dir_test LABEL unit SOURCES data_dir_test.cpp)
feedsim_add_test(arm_bindings_test LABEL unit SOURCES arm_bindings_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(arm_bindings_test PRIVATE PkgConfig::LUA)
feedsim_add_test(pace_test LABEL unit SOURCES pace_test.cpp)
feedsim_add_test(trace_recorder_test LABEL unit SOURCES trace_recorder_test.cpp)
feedsim_add_test(meal_recorder_test LABEL unit SOURCES meal_recorder_test.cpp)
feedsim_add_test(sequencer_host_test LABEL unit SOURCES sequencer_host_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(sequencer_host_test PRIVATE PkgConfig::LUA)
feedsim_add_test(session_test LABEL unit SOURCES session_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src
                 LONG Collisions.BrokenVariantsFail)
target_link_libraries(session_test PRIVATE PkgConfig::LUA)
add_dependencies(session_test feedsim)
feedsim_add_test(viewer_core_test LABEL unit SOURCES viewer_core_test.cpp)
target_link_libraries(viewer_core_test PRIVATE feedsim_viewer_core)
# The viewer's window and pictures, under xvfb-run (Xvfb and Mesa's software OpenGL); only in a
# build with the viewer.
if(FEEDSIM_HAVE_VIEWER)
  find_package(PNG REQUIRED)
  feedsim_add_test(viewer_render_test LABEL viewer SOURCES viewer_render_test.cpp)
  target_link_libraries(viewer_render_test PRIVATE PNG::PNG)
  add_dependencies(viewer_render_test feedsim)
endif()
feedsim_add_test(layers_test LABEL unit SOURCES layers_test.cpp)
feedsim_add_test(run_outputs_test LABEL unit SOURCES run_outputs_test.cpp)
add_dependencies(run_outputs_test feedsim)
feedsim_add_test(scenario_input_test LABEL unit SOURCES scenario_input_test.cpp)
add_dependencies(scenario_input_test feedsim)
feedsim_add_test(fuzz_regressions_test LABEL unit SOURCES fuzz_regressions_test.cpp fuzz/fuzz_targets.cpp
                 INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(fuzz_regressions_test PRIVATE PkgConfig::LUA)
feedsim_add_test(bench_test LABEL unit SOURCES bench_test.cpp LONG BenchCommand.QuickWritesEveryFigure BenchCommand.ASoakWritesItsFigures)
target_link_libraries(bench_test PRIVATE feedsim_benchkit)
add_dependencies(bench_test feedsim)
feedsim_add_test(sweep_test LABEL unit SOURCES sweep_test.cpp)
feedsim_add_test(experiment_test LABEL unit SOURCES experiment_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(experiment_test PRIVATE feedsim_cli)
add_dependencies(experiment_test feedsim)
add_dependencies(sweep_test feedsim)

# Scenario tests: every scripts/scenarios/*.lua is a simulated user whose asserts must hold
# (`feedsim run` exits non-zero on any Lua error, with file:line).
file(GLOB FEEDSIM_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/scenarios/*.lua)
foreach(scenario ${FEEDSIM_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME Scenario.${name} COMMAND $<TARGET_FILE:feedsim> run ${scenario} --quiet WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Scenario.${name} PROPERTIES LABELS scenario)
endforeach()
# The default meal (issue 5's acceptance: ≤ 10 % left, ≥ 80 % of bites deliver, < 5 % spilled,
# no safety stop, no arm–head contact) simulates ~28 minutes of eating: about 10 minutes of wall
# time on one core. Scheduled first (COST) so the other tests run beside it under `ctest -j`.
set_tests_properties(Scenario.default_meal PROPERTIES COST 100000 TIMEOUT 2700 LABELS meal)
feedsim_add_test(docs_examples_test LABEL unit SOURCES docs_examples_test.cpp INCLUDES ${PROJECT_SOURCE_DIR}/engine/src)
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
  set_tests_properties(Collision.${name} PROPERTIES LABELS scenario)
endforeach()
# with the default meal's 350 mL of food: a long one
set_tests_properties(Collision.normal_meal PROPERTIES LABELS meal)
# At half the physics step the same expectations hold (docs/report.md § Invariance): the spoon
# scooping 3 cm off beside the wall presses the soft floor as hard at 1.25 ms as at 2.5 ms (it
# pressed 8.2 N against 4.2 N, over its 5 N expectation, while each of the contact's manifold
# points was a whole spring).
add_test(NAME Collision.plate_moved_half_step
         COMMAND $<TARGET_FILE:feedsim> run tests/collisions/plate_moved.lua --quiet --set physics.step_s=0.00125
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Collision.plate_moved_half_step PROPERTIES LABELS scenario)

# Configurations of the workspace sweep (docs/sweeps.md §7) that once failed: Sweep.NAME runs its
# short meal at seed 1 with the given scene settings (FIELD=VALUE, as `--set`).
function(feedsim_add_sweep_case name)
  set(sets)
  foreach(setting ${ARGN})
    list(APPEND sets --set "${setting}")
  endforeach()
  add_test(NAME Sweep.${name} COMMAND $<TARGET_FILE:feedsim> run scripts/sweeps/short_meal.lua --seed 1 --quiet ${sets}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Sweep.${name} PROPERTIES LABELS scenario)
endfunction()
# 2026-12-25: the 8 cm plate at (0.40, -0.30), the head turned -12 deg. Bite 2's carry to the mouth
# meets joint 3's position-limit margin, then joint 6's velocity limit; at the ticks the feedback
# alone kept the command within the limits the controller took the tip's lag for a block's and let
# the reference run on, 10.5 mm ahead. Now the controller waits (docs/motion.md §5.3).
feedsim_add_sweep_case(TheCarryWaitsForATipTheWristHoldsBack
  "plate.inner_radius = 0.08" "plate.pose.xyz = {0.4, -0.3, 0.746}" "head.pose.rpy = {0, 0, -0.21436}"
  "head.pose.xyz = {-0.089745, -0.0098, 1.237182}" "user.record_error = {-0.008729, 0.005781, -0.004801}")
# 2026-12-25: the 13 cm plate at (0.55, 0.20). Initialization reached 2 edge points: of the others,
# three jogs down to the edge stalled with the bowl on the plate's rim (12.7 N). The simulated user
# now backs up and comes straight down over the edge (session.user's record_edges).
feedsim_add_sweep_case(AnEdgeJogHeldByTheRimComesStraightDown
  "plate.inner_radius = 0.13" "plate.pose.xyz = {0.55, 0.2, 0.746}" "head.pose.rpy = {0, 0, -0.039177}"
  "head.pose.xyz = {-0.069918, -0.033432, 1.203554}" "user.record_error = {-0.000445, -0.005511, 0.004639}")

# Golden trace hashes (tests/goldens/trace_hashes.txt, `make goldens` rewrites them): one test a
# line, TraceHash.NAME.SEED, runs the scenario and compares its trace hash with the file's.
set(FEEDSIM_TRACE_HASHES ${CMAKE_CURRENT_SOURCE_DIR}/goldens/trace_hashes.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FEEDSIM_TRACE_HASHES})
file(STRINGS ${FEEDSIM_TRACE_HASHES} FEEDSIM_TRACE_HASH_LINES REGEX "^[^#]")
foreach(line ${FEEDSIM_TRACE_HASH_LINES})
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(GET fields 0 scenario)
  list(GET fields 1 seed)
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME TraceHash.${name}.${seed}
           COMMAND ${CMAKE_COMMAND} -DFEEDSIM=$<TARGET_FILE:feedsim> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/trace_hashes
                   -DSCENARIO=${scenario} -DSEED=${seed} -P ${CMAKE_CURRENT_SOURCE_DIR}/goldens/trace_hashes.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(TraceHash.${name}.${seed} PROPERTIES LABELS scenario)
endforeach()

# The simulated users of issue 17 (scripts/users/, docs/users.md): the manual-control user
# delivers food with the jog keys only; the feeding-mode user eats a short meal; their timing
# follows the run's seed (the same seed, the same trace hash; another seed, another).
add_test(NAME Users.ManualDeliversWithJogKeysOnly
         COMMAND $<TARGET_FILE:feedsim> run ${CMAKE_CURRENT_SOURCE_DIR}/users/manual_jog_only.lua --seed 1 --quiet
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME Users.FeedingUserEatsAShortMeal
         COMMAND $<TARGET_FILE:feedsim> run ${CMAKE_CURRENT_SOURCE_DIR}/users/feeding_short_meal.lua --seed 1 --quiet
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME Users.TimingIsSeeded
         COMMAND ${CMAKE_COMMAND} -DFEEDSIM=$<TARGET_FILE:feedsim> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/users_seeded
                 -DSCENARIO=tests/users/timing_short.lua -P ${CMAKE_CURRENT_SOURCE_DIR}/users/seeded.cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Users.ManualDeliversWithJogKeysOnly Users.FeedingUserEatsAShortMeal Users.TimingIsSeeded
                     PROPERTIES LABELS scenario)

# The installed package: `cmake --install` into a temporary prefix, docs/examples/ built against
# it out of tree and run, the installed `feedsim run` from another folder (tests/install_test.sh).
add_test(NAME Install.ThePackageBuildsTheExampleAndRunsFromElsewhere
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Install.ThePackageBuildsTheExampleAndRunsFromElsewhere PROPERTIES LABELS install TIMEOUT 900)

list(JOIN FEEDSIM_TEST_LABELS "," labels)
add_test(NAME Labels.EveryTestHasOne
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DLABELS=${labels}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_labels.cmake)
set_tests_properties(Labels.EveryTestHasOne PROPERTIES LABELS unit)
