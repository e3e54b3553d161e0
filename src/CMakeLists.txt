# The feedsim command line: build/bin/feedsim.
file(GLOB FEEDSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_library(feedsim_cli STATIC ${FEEDSIM_CLI_SOURCES})
target_include_directories(feedsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(feedsim_cli PUBLIC feedsim_engine feedsim_benchkit PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(feedsim_cli PRIVATE FEEDSIM_VERSION="${PROJECT_VERSION}")
# Unity batches of cli/ only: every command file has its own kSpec and helpers in an anonymous namespace.
feedsim_unity(feedsim_cli)
file(GLOB _command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
set_source_files_properties(${_command_sources} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_subdirectory(viewer)
# `feedsim view` comes from the viewer when it is built, else it says that it is not.
if(FEEDSIM_HAVE_VIEWER)
  add_executable(feedsim main.cpp)
  target_link_libraries(feedsim PRIVATE feedsim_viewer feedsim_cli)
else()
  add_executable(feedsim main.cpp viewer/view_unavailable.cpp)
  target_link_libraries(feedsim PRIVATE feedsim_cli)
endif()
