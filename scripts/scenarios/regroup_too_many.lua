-- More regroup passes than the plate has room for (issue 16 §1: "every plan is checked whole
-- before anything moves"): five passes 2 cm apart on the default 10.5 cm plate would end on a
-- radius below 2 cm. The third Gather press is refused at once with the reason and what to
-- change, and nothing moves (before: found ~57 s into the arcs).
set_scene("user.regroup_passes", 5)
set_scene("user.regroup_pass_step", 0.02)
local user = require("session.user")
user.initialize()
assert(step("gather").detail == "go_back")
assert(step("gather").detail == "to_bottom")
local p0 = robot().pusher.xyz
local t0 = now()
local e = step("gather")
assert(e.kind == "refused" and e.detail:find("5 regroup passes need an inner radius of at least", 1, true)
       and e.detail:find("user.regroup_passes", 1, true), e.kind .. ": " .. e.detail)
assert(now() - t0 < 0.5, "refused at once")
assert(user.distance(robot().pusher.xyz, p0) < 1e-4, "nothing moved")
assert(state() == "at_bottom", state())
