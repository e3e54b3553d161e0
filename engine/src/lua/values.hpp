// Small value conversions shared by the bindings (private to the engine); none raises.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <lua.hpp>

namespace feedsim::lua {

// Pushes {x, y, z}.
void pushVec3(lua_State* L, const Eigen::Vector3d& v);
// The value at `index` as a vector: a table of exactly 3 finite numbers; nullopt otherwise.
std::optional<Eigen::Vector3d> toVec3(lua_State* L, int index);

}  // namespace feedsim::lua
