cmake_minimum_required(VERSION 3.22)
project(feedsim VERSION 0.1.0 LANGUAGES CXX)

# Build options (Box2D style): viewer, tests, benchmarks, sanitizers.
option(FEEDSIM_VIEWER "Build the interactive viewer (needs GLFW, OpenGL, Dear ImGui)" ON)
option(FEEDSIM_TESTS "Build the GoogleTest unit tests and register CTest scenarios" ON)
option(FEEDSIM_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(FEEDSIM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FEEDSIM_WERROR "Treat compiler warnings as errors" OFF)
option(FEEDSIM_FUZZ "Build only the engine and the libFuzzer targets (clang; ASan + UBSan)" OFF)
# Each library listed in feedsim_unity() is compiled as a few unity translation units (up to 8
# sources each): about a minute less of a clean build on 2 cores; OFF checks that every source
# compiles on its own (docs/testing.md).
option(FEEDSIM_UNITY_BUILD "Compile the engine layers, the bench kit and the viewer core as unity builds" ON)
function(feedsim_unity target)
  if(FEEDSIM_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(FEEDSIM_WERROR)
  add_compile_options(-Werror)
endif()
# Determinism: no fused multiply-add contraction, so results do not depend on the CPU's FMA unit.
add_compile_options(-ffp-contract=off)
if(FEEDSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FEEDSIM_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ (Debian: clang, libclang-rt-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FEEDSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Dependencies: Debian packages only (tools/setup.sh installs them) -----------------------
find_package(PkgConfig REQUIRED)
# Bullet's double-precision build (libbullet-dev ships bullet-float64.pc); defines BT_USE_DOUBLE_PRECISION.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(assimp REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
# JSON reading (run reports read back by the command line: bench's fidelity figure).
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(engine)
# The data folder of the build tree: build/bin/* find ../share/feedsim (dataDir(), data_dir.hpp),
# here a link to the source tree; an installed tree has PREFIX/share/feedsim instead.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/share/feedsim SYMBOLIC)
if(FEEDSIM_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(bench)  # the benchmark kit `feedsim bench` links; the micro-benchmarks with FEEDSIM_BENCH
add_subdirectory(src)
add_subdirectory(tools)

# `cmake --install`: the engine as a CMake and pkg-config package, the command, the data folder;
# `make deb`: the same as a Debian package (CPack).
include(cmake/FeedsimInstall.cmake)
include(cmake/FeedsimPackage.cmake)

if(FEEDSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
