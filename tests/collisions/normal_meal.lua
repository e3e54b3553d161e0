-- A normal meal in the default scene: initialization, three bites, a regrouping. Nothing of the
-- arm or the tool holder may touch the head, no utensil may press the mouth above 2 N, the
-- safety monitor must never stop the arm, and the pusher must stay off the table.
expect.no_contact("j2n6s300_*", "head")
expect.no_contact("tool_holder", "head")
expect.max_force("spoon", "head/mouth", 2)
expect.max_force("spoon", "head/face", 10)
expect.no_contact("pusher", "table")
expect.no_safety_stop()
local user = require("session.user")
user.initialize()
for _ = 1, 3 do
  for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do assert(step("eat").detail == name) end
  wait(1)
end
for _, name in ipairs({ "go_back", "to_bottom", "regroup" }) do assert(step("gather", 120).detail == name) end
