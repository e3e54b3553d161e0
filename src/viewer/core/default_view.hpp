// What `feedsim view` opens when given no file and no --scene: the default meal
// (scripts/scenarios/default_meal.lua), its food on the plate, for the user to drive.
#pragma once

#include "feedsim/error.hpp"
#include "viewer/core/live_session.hpp"

namespace feedsim::viewer {

// The default meal's scene, scene settings (350 mL of food, its user.* fields) and seed, read by
// running the scenario headless until its simulation starts (one tick); none of its key events.
// Error: the scenario's, when it does not start a simulation.
Result<LiveOptions> defaultMeal();

}  // namespace feedsim::viewer
