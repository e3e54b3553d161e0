# A program of yours against an installed feedsim (docs/examples/README.md):
#   cmake -S docs/examples -B /tmp/example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build /tmp/example
cmake_minimum_required(VERSION 3.22)
project(feedsim_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(feedsim 0.1 REQUIRED)
add_executable(scoop_report scoop_report.cpp)
target_link_libraries(scoop_report PRIVATE feedsim::engine)
