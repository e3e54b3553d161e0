-- One bite of a small meal for the golden trace hashes (trace_hashes.txt): 40 mL of food, whose
-- heap depends on the seed, initialization by Record, then Eat held through to_plate, scoop and
-- to_mouth, and 2 s at the mouth. Seconds to run, yet the physics of the food, the controller and
-- the sequencer are all in its trace.
set_scene("food.volume_ml", 40)
set_scene("user.scoop_clearance", 0.0005)
expect.food_delivered_at_least(1)
expect.no_safety_stop()
local user = require("session.user")
user.initialize()
for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do
  local e = step("eat")
  assert(e.kind == "end" and e.detail == name, "expected " .. name .. " to end, got " .. e.kind .. " " .. e.detail)
end
wait(2)
