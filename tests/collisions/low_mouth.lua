-- A mouth recorded 6 cm lower than usual (the user slumped): bites still reach it without the
-- spoon pressing the lips or the face, and nothing of the arm touches the head.
expect.no_contact("j2n6s300_*", "head")
expect.no_contact("tool_holder", "head")
expect.max_force("spoon", "head/mouth", 2)
expect.no_safety_stop()
local user = require("session.user")
user.record_plate_centre()
user.record_edges(user.DEFAULT_EDGES)
local m = scene().mouth.xyz
user.move_along("spoon", { m[1] + 0.12, m[2], m[3] - 0.06 }, { 0, 1, 0 }, { 0, 0, 1 }, 0.002)
user.jog_to({ m[1] + 0.05, m[2], m[3] - 0.06 }, "spoon", 0.0005)
assert(user.record().detail:find("mouth", 1, true))
for _ = 1, 2 do
  for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do assert(step("eat").detail == name) end
end
