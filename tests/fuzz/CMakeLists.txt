# libFuzzer targets (FEEDSIM_FUZZ, clang): build-fuzz/bin/fuzz_{urdf,scene,keys,lua}; `make fuzz`.
foreach(t urdf scene keys lua)
  add_executable(fuzz_${t} fuzz_entry.cpp fuzz_targets.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE FEEDSIM_FUZZ_TARGET=${t})
  target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
  target_link_libraries(fuzz_${t} PRIVATE feedsim_engine PkgConfig::LUA)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
