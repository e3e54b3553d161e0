-- Eat from the bottom of the plate (Gather, Gather, Eat; issue 16 §1): the pusher sits on the
-- floor against the wall, and the straight move to the scoop turned the wrist with the spoon
-- swept through the wall (~218 N on the wall, ~134 N on the rim, then a tracking-error stop).
-- to_plate now lifts the hand clear of the plate first (a via pose straight above), so the
-- cycle runs, and neither utensil presses the plate.
expect.max_force("pusher", "plate/*", 20)
expect.max_force("spoon", "plate/*", 20)
expect.no_safety_stop()
local user = require("session.user")
user.initialize()
assert(step("gather").detail == "go_back")
assert(step("gather").detail == "to_bottom")
assert(state() == "at_bottom", state())
for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do
  local e = step("eat")
  assert(e.kind == "end" and e.detail == name, e.kind .. " " .. e.detail)
end
-- and Gather from the bottom again, then the whole regroup, then Eat from there
assert(step("gather").detail == "go_back")
assert(step("gather").detail == "to_bottom")
assert(step("gather", 120).detail == "regroup")
for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do
  local e = step("eat")
  assert(e.kind == "end" and e.detail == name, e.kind .. " " .. e.detail)
end
