-- The regrouping sequence in the default scene: the pusher sweeps the floor 2 mm above it and
-- 3 cm inside the wall, so it touches neither the table, nor the rim, nor the floor; the tool
-- holder and the spoon stay off the plate while it does.
expect.no_contact("pusher", "table")
expect.no_contact("pusher", "plate/rim")
expect.no_contact("tool_holder", "plate")
expect.no_contact("spoon", "plate/rim")
expect.no_safety_stop()
local user = require("session.user")
user.initialize()
for _, name in ipairs({ "go_back", "to_bottom", "regroup" }) do assert(step("gather", 120).detail == name) end
