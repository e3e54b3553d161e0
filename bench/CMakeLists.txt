# Benchmarks (docs/performance.md). The kit (timed runs, the floor, the scaling sweep, load
# times) is a library `feedsim bench` links; it is always built. The Google Benchmark
# micro-benchmarks (feedsim-microbench) are built with FEEDSIM_BENCH.
file(GLOB FEEDSIM_BENCHKIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kit/*.cpp)
add_library(feedsim_benchkit STATIC ${FEEDSIM_BENCHKIT_SOURCES})
feedsim_unity(feedsim_benchkit)
target_include_directories(feedsim_benchkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(feedsim_benchkit PUBLIC feedsim_engine)

if(FEEDSIM_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB FEEDSIM_MICROBENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
  add_executable(feedsim-microbench ${FEEDSIM_MICROBENCH_SOURCES})
  target_link_libraries(feedsim-microbench PRIVATE feedsim_benchkit benchmark::benchmark benchmark::benchmark_main)
endif()
