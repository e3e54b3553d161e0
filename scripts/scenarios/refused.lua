-- Presses that make no sense in the current state are refused with an event saying why, and
-- nothing moves (paper Section IV; issue 4): Eat and Gather before the plate and the mouth are
-- known, Record while the arm moves, jogging during a step, Eat while a Gather step is paused.
local user = require("session.user")

local function refused_by(key, text)
  local first = #events() + 1
  local p0 = robot().spoon.xyz
  press(key)
  local found
  for _, e in ipairs(events(first)) do
    if e.kind == "refused" and e.detail:find(text, 1, true) then found = e end
  end
  assert(found, key .. " was not refused with '" .. text .. "'")
  assert(user.distance(robot().spoon.xyz, p0) < 1e-4, key .. " moved the arm")
  return found
end

refused_by("eat", "Eat needs the plate")
refused_by("gather", "Gather needs the plate")
user.record_plate_centre()
refused_by("eat", "Eat needs the mouth")
refused_by("gather", "Gather needs the mouth")
user.record_edges(user.DEFAULT_EDGES)
user.record_mouth()

-- Record while a step runs
hold("eat")
wait_event("start", 2, "to_plate")
wait(0.5)
press("record")
local ok = false
for _, e in ipairs(events()) do ok = ok or (e.kind == "refused" and e.detail:find("Record while the arm is moving", 1, true)) end
assert(ok, "Record refused while moving")
-- a jog key during a step
press("jog+x")
ok = false
for _, e in ipairs(events()) do ok = ok or (e.kind == "refused" and e.detail:find("jogging is for placing the arm", 1, true)) end
assert(ok, "jog refused during a step")
release("eat")
wait_event("pause", 1)
wait_until(function() return robot().speed < 1e-4 end, 2, "at rest")
-- Gather on the paused Eat step goes back (not refused); then, with go_back paused, Eat is refused
hold("gather")
wait_event("start", 2, "go_back")
wait(0.3)
release("gather")
wait_event("pause", 1, "go_back")
wait_until(function() return robot().speed < 1e-4 end, 2, "at rest")
refused_by("eat", "go_back is paused; press gather to go on")
assert(#recorded().mouth == 3)
