-- The initialization alone (paper Section III.A) as the simulated user does it (session.user):
-- the plate centre, the default edge points, the mouth, on whatever plate and head the sweep
-- sets. It succeeds when every Record lands (no jog stalls on the way: a pose the arm cannot
-- take there). scripts/sweeps/reach.lua maps where that is (docs/sweeps.md §7).
local user = require("session.user")
expect.no_safety_stop()
expect.max_force("pusher", "plate/*", 20)
expect.max_force("spoon", "plate/*", 20)
local kinds = {}
for _, e in ipairs(user.initialize()) do kinds[#kinds + 1] = e.kind end
log("initialized: " .. table.concat(kinds, ", "))
