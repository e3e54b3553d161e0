// The fuzz targets (libFuzzer, `make fuzz`) as plain functions, so that a normal test can replay
// their seed corpora and every crash kept in tests/fuzz/regressions/ (fuzz_regressions_test).
// Each takes arbitrary bytes, must never crash, hang or leak, and aborts on a broken invariant.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace feedsim::fuzz {

// URDF text, then optionally a NUL byte and the bytes of a mesh file, written as m.obj, m.ply,
// m.stl and m.dae beside the URDF (which may name any of them); loadUrdfFile with meshes.
void urdf(const std::uint8_t* data, std::size_t size);
// A scene file (Lua): loadSceneFile.
void scene(const std::uint8_t* data, std::size_t size);
// A key log: parseKeys, and formatKeys of what it accepts parses back to the same log.
void keys(const std::uint8_t* data, std::size_t size);
// A Lua source run in the sandbox under the instruction budget, the wall clock and the memory limit.
void lua(const std::uint8_t* data, std::size_t size);

// The target named `name` ("urdf", "scene", "keys", "lua"), or null.
using Target = void (*)(const std::uint8_t*, std::size_t);
Target target(const std::string& name);

}  // namespace feedsim::fuzz
