// Small value conversions shared by the bindings (private to the engine); none raises.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <lua.hpp>

#include "feedsim/error.hpp"

namespace feedsim::lua {

// Pushes {x, y, z}.
void pushVec3(lua_State* L, const Eigen::Vector3d& v);
// The value at `index` as a vector: a table of exactly 3 finite numbers; nullopt otherwise.
std::optional<Eigen::Vector3d> toVec3(lua_State* L, int index);
// Pushes true (returns 1), or false and the message (returns 2): a refusal is an answer to the
// script, not a script error.
int pushStatus(lua_State* L, const Status& s);

}  // namespace feedsim::lua
