-- A user jogs the spoon down onto the table beside the plate and keeps pushing for 2 s: the jog
-- stops advancing once the tip is held back, and the force limit (limits.contact_force_n, 40 N)
-- bounds the push (~22 N; ~71 N before it bounded jogs); the contact is reported; no safety stop
-- (the table is not the user).
expect.contact("spoon", "table")
expect.max_force("spoon", "table", 40)  -- the force limit
expect.max_penetration("spoon", "table", 0.002)
expect.no_safety_stop()
local user = require("session.user")
local z = scene().table_z
user.jog_to({ 0.50, -0.24, 0.86 }, "spoon", 0.002)   -- up, clear of the plate's rim
user.jog_to({ 0.50, -0.24, z + 0.03 }, "spoon", 0.002)
hold("jog-y")  -- the level spoon's -y is down
wait(2)
local limit = robot().limit  -- held back: by the reference's lag, or stopped by the force limit
assert(limit:find("jog blocked", 1, true) or limit:find("force limit", 1, true), limit)
release("jog-y")
wait(0.5)
assert(robot().speed < 1e-3, "holds")
