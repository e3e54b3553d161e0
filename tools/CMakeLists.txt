# feedsim-assetgen: writes our own generated assets (JACO2 URDF and meshes, utensils, plates, head,
# table) into a folder. `make assets` regenerates assets/; a CTest checks assets/ is up to date.
file(GLOB FEEDSIM_ASSETGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assetgen/*.cpp)
add_executable(feedsim-assetgen ${FEEDSIM_ASSETGEN_SOURCES})
target_link_libraries(feedsim-assetgen PRIVATE feedsim_engine)
