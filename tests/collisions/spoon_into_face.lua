-- A user jogs the spoon past the lips into the face: the safety monitor must stop the arm (a
-- utensil pressing the face above 10 N), back the spoon off the face, and jogging must end until
-- the keys are pressed again.
expect.safety_stop()
expect.contact("spoon", "head/*")
expect.no_contact("j2n6s300_*", "head")
local user = require("session.user")
user.record_mouth()
local m = scene().mouth.xyz
pcall(user.jog_to, { m[1] - 0.04, m[2], m[3] }, "spoon", 0.0005, 5)  -- it cannot get there
local stop
for _, e in ipairs(events()) do if e.kind == "safety_stop" then stop = stop or e end end
assert(stop, "a safety_stop event")
assert(stop.detail:find("utensil presses", 1, true), stop.detail)
assert(state() == "idle", "jogging ended: " .. state())
-- and it backed off: a second later nothing touches the head
wait(1)
local retreat = false
for _, e in ipairs(events()) do retreat = retreat or e.kind == "retreat" end
assert(retreat, "a retreat event")
for _, c in ipairs(robot().contacts) do assert(not (c.a:find("^head") or c.b:find("^head")), "still touching " .. c.a .. " / " .. c.b) end
