-- Toggle mode (paper Section VII.B, for users who cannot hold a button): a press starts a step,
-- which runs to its end with nothing held; a press while it runs stops it (paused in place); the
-- step's button pressed again goes on.
set_scene("user.mode", "toggle")
local user = require("session.user")
user.initialize()

press("eat")  -- a short press: the step goes on after the release
wait_event("end", 30, "to_plate")
assert(state() == "at_plate")
press("eat")
wait_event("end", 30, "scoop")
press("eat")
wait(1.5)
assert(state() == "to_mouth" and robot().speed > 0.02, "running with nothing held")
local first = #events() + 1
press("gather")  -- any button stops the running step
local p = wait_event("pause", 1, nil, first)
assert(p.detail == "to_mouth", p.detail)
wait_until(function() return robot().speed < 1e-4 end, 2, "at rest")
local held = robot().spoon.xyz
wait(2)
assert(user.distance(robot().spoon.xyz, held) < 1e-4, "stopped in place")
local e = step("eat")  -- the step's own button resumes it
assert(e.kind == "end" and e.detail == "to_mouth", e.kind .. " " .. e.detail)
assert(user.distance(robot().spoon.xyz, recorded().mouth) < 0.0005, "at the mouth")
