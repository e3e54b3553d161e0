-- The plate initialized from edge points alone (no centre press; issue 16 §2): the floor height
-- is the edge points' mean height minus user.edge_height (the 2.5 cm above the floor at which
-- the user records them, docs/conventions.md), not their height itself, so to_plate brings the
-- spoon to the scoop's start height above the real floor (before: 2.5 cm too high, and the
-- arm stopped 33 mm above the floor).
local user = require("session.user")
local sc = scene()
local fitted
for _, e in ipairs(user.record_edges(user.DEFAULT_EDGES)) do fitted = fitted or (e.kind == "fitted" and e) end
assert(fitted, "three edge points fit the plate")
user.record_mouth()
local rec = recorded()
assert(math.abs(rec.plate_centre[3] - sc.floor_z) < 0.002,
       string.format("floor recorded %.1f mm from the real floor", (rec.plate_centre[3] - sc.floor_z) * 1000))
assert(step("eat").detail == "to_plate")
local dz = robot().spoon.xyz[3] - sc.floor_z
-- the scoop's start: its depth (5 mm) + user.scoop_clearance (0) above the floor
assert(math.abs(dz - 0.005) < 0.003, string.format("at the scoop's start, 5 mm above the floor (%.1f mm)", dz * 1000))
