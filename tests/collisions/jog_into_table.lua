-- A user jogs the spoon down onto the table beside the plate and keeps pushing for 2 s: the jog
-- stops advancing once the tip is held back (the push stays bounded), and the contact is
-- reported; no safety stop (the table is not the user).
expect.contact("spoon", "table")
expect.max_force("spoon", "table", 100)
expect.max_penetration("spoon", "table", 0.002)
expect.no_safety_stop()
local user = require("session.user")
local z = scene().table_z
user.jog_to({ 0.50, -0.24, 0.86 }, "spoon", 0.002)   -- up, clear of the plate's rim
user.jog_to({ 0.50, -0.24, z + 0.03 }, "spoon", 0.002)
hold("jog-y")  -- the level spoon's -y is down
wait(2)
assert(robot().limit:find("jog blocked", 1, true), robot().limit)
release("jog-y")
wait(0.5)
assert(robot().speed < 1e-3, "holds")
