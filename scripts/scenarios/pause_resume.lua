-- Hold-to-move (paper Section IV): the arm moves only while the button is held. Releasing Eat in
-- the middle of a step pauses it: the tip comes to rest within the acceleration-limited stop
-- distance v^2 / 2a; pressing Eat again resumes the same step, which ends where it would have.
local user = require("session.user")
user.initialize()
local sc = scene()
assert(step("eat").detail == "to_plate")
assert(step("eat").detail == "scoop")

hold("eat")
wait_event("start", 5, "to_mouth")
wait(1.2)
local r = robot()
local v, p0 = r.speed, r.spoon.xyz
assert(v > 0.05, "moving fast before the release: " .. v)
release("eat")
local pause = wait_event("pause", 1)
assert(pause.detail == "to_mouth")
wait_until(function() return robot().speed < 1e-4 end, 2, "the tip at rest")
local travelled = user.distance(robot().spoon.xyz, p0)
-- motions (and their pauses) use 90 % of the limits: the stop distance is v^2 / (2 * 0.9 a)
local limit = v * v / (2 * 0.9 * sc.linear_accel)
log(string.format("released at %.3f m/s: stopped after %.1f mm (v^2/(2 * 0.9 a) = %.1f mm)", v, travelled * 1000, limit * 1000))
assert(travelled <= limit + 0.0005, "stopped within the acceleration-limited distance")
-- it stays paused while nothing is held
local held = robot().spoon.xyz
wait(2)
assert(user.distance(robot().spoon.xyz, held) < 1e-4, "holds still while paused")
assert(state() == "to_mouth")
-- pressing Eat resumes the same step to its end: the recorded mouth
local e = step("eat")
assert(e.kind == "end" and e.detail == "to_mouth", e.kind .. " " .. e.detail)
local resumed = false
for _, ev in ipairs(events()) do resumed = resumed or (ev.kind == "resume" and ev.detail == "to_mouth") end
assert(resumed, "a resume event")
local d = user.distance(robot().spoon.xyz, recorded().mouth)
log(string.format("ended %.2f mm from the recorded mouth", d * 1000))
assert(d < 0.0005, "resumed to the same end pose")
