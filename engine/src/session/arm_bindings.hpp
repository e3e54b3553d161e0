// Thin Lua bindings of the arm interface (private to the engine): globals arm_move_to,
// arm_scoop, arm_regroup, arm_pause, arm_resume, arm_stop, arm_jog, arm_busy, arm_paused,
// arm_state and arm_tip, which scripts/feeding/arm.lua gathers into the `arm` table. Motions
// return true, or false and the refusal message; bad arguments are Lua errors naming the field.
#pragma once

#include "feedsim/arm_interface.hpp"
#include "lua/lua_state.hpp"

namespace feedsim::lua {

// Registers the bindings in `lua`, each calling `arm` (which must outlive the state).
Status bindArm(LuaState& lua, ArmInterface& arm);

}  // namespace feedsim::lua
