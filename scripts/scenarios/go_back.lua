-- Gather as "go back" (paper Section IV): in the middle of a cycle -- while the spoon is on its
-- way to the mouth -- a Gather press interrupts the eating cycle and returns to the plate, ready
-- to scoop again; the next Eat press scoops (the cycle did not have to be completed).
local user = require("session.user")
user.initialize()

assert(step("eat").detail == "to_plate")
assert(step("eat").detail == "scoop")
-- hold Eat on the way to the mouth, and press Gather half way
hold("eat")
wait_event("start", 5, "to_mouth")
wait(1.5)
assert(state() == "to_mouth" and robot().speed > 0.02, "moving to the mouth")
local e = step("gather")
assert(e.kind == "end" and e.detail == "go_back", "go_back ended, got " .. e.kind .. " " .. e.detail)
release("eat")
local seen = {}
for _, ev in ipairs(events()) do seen[ev.kind .. " " .. ev.detail] = true end
assert(seen["interrupted to_mouth"], "to_mouth was interrupted")
assert(state() == "at_plate", "back at the plate, got " .. state())
-- the spoon is at a scoop target, ready to scoop: level-ish, just above the plate floor
local sc = scene()
assert(math.abs(robot().spoon.xyz[3] - (sc.floor_z + 0.008)) < 0.003, "at the scoop's start height")
assert(step("eat").detail == "scoop", "the next Eat scoops")
assert(step("eat").detail == "to_mouth", "and the cycle goes on")
