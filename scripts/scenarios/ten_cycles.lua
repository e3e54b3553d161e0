-- Ten full eating cycles by Eat presses only (paper Section III.B): after the initialization,
-- each press runs one step -- to the plate, scoop, to the mouth -- and the simulated user holds
-- Eat until the step ends, waits 2 s at the mouth, and presses again. Every cycle scoops at a
-- new target of the sideways pattern (Fig. 2), and the last centimetres to the mouth are slow.
local user = require("session.user")
user.initialize()

local order = { "to_plate", "scoop", "to_mouth" }
local targets = {}
for cycle = 1, 10 do
  for k, name in ipairs(order) do
    local e = step("eat")
    assert(e.kind == "end" and e.detail == name,
           string.format("cycle %d step %d: expected the end of %s, got %s %s", cycle, k, name, e.kind, e.detail))
    if name == "to_plate" then targets[#targets + 1] = robot().spoon.xyz end
  end
  assert(state() == "at_mouth", "at the mouth after cycle " .. cycle)
  wait(2)
end

-- successive targets move sideways: no two neighbours are the same point
for i = 2, #targets do
  local d = user.distance(targets[i], targets[i - 1])
  assert(d > 0.01, string.format("target %d is %.1f mm from the one before", i, d * 1000))
end
-- the spoon ended at the recorded mouth every time
local r = recorded()
assert(user.distance(robot().spoon.xyz, r.mouth) < 0.001, "at the recorded mouth")
local ends = 0
for _, e in ipairs(events()) do if e.kind == "end" and e.detail == "to_mouth" then ends = ends + 1 end end
assert(ends == 10, "10 cycles, got " .. ends)
