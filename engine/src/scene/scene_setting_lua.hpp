// Scene settings on Lua tables (private to the engine): a SceneSetting written into a scene
// table, and a Lua value read back as a setting's value. Raw access only: nothing raises.
#pragma once

#include <lua.hpp>

#include "feedsim/error.hpp"
#include "feedsim/scene.hpp"

namespace feedsim::lua {

// Sets table[field] (dotted path; missing intermediate tables are created) for the table at
// stack `index`. Error when a field on the way is not a table: "set user.mode.x: 'user.mode' is not a table".
Status applySceneSetting(lua_State* L, int index, const SceneSetting& setting);
// The value at stack `index` as a setting value: a number, boolean, string or a sequence of
// numbers; `what` names it in errors ("set_scene: value of 'user.mode' must be ...").
Result<SceneSetting::Value> settingValue(lua_State* L, int index, const std::string& what);

}  // namespace feedsim::lua
