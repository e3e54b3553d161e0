-- The regrouping sequence (paper Sections III.C and IV): Gather pressed three times in a row --
-- "go back" to the plate, then to the bottom of the plate with the pusher facing left, then the
-- regrouping: the arc along the inner edge on the left, back to the bottom facing right, the
-- arc on the right. Then Eat starts a new cycle at the plate.
local user = require("session.user")
user.initialize()

assert(step("gather").detail == "go_back")
assert(step("gather").detail == "to_bottom")
assert(state() == "at_bottom")
local sc = scene()
local c, R = sc.plate_centre, sc.plate_radius
-- at the bottom of the plate (its point towards the user), the pusher down near the floor
local p = robot().pusher.xyz
local bottom = math.deg(math.atan(p[2] - c[2], p[1] - c[1]))
log(string.format("bottom of the plate at %.1f deg, pusher tip %.1f mm above the floor", bottom, (p[3] - sc.floor_z) * 1000))
assert(math.abs(math.abs(bottom) - 180) < 10, "the bottom faces the user (-x): " .. bottom)

-- the third press: hold Gather through the whole sequence, watching the pusher
hold("gather")
local arcs, min_r, max_r, min_a, max_a = {}, 1, 0, 1e9, -1e9
local done
repeat
  wait(0.01)
  local r = robot()
  if r.motion == "regroup" then
    local q = r.pusher.xyz
    local rr = math.sqrt((q[1] - c[1]) ^ 2 + (q[2] - c[2]) ^ 2)
    local a = math.deg(math.atan(q[2] - c[2], q[1] - c[1])) % 360
    min_r, max_r = math.min(min_r, rr), math.max(max_r, rr)
    min_a, max_a = math.min(min_a, a), math.max(max_a, a)
    assert(q[3] - sc.floor_z < 0.01, "the pusher stays on the floor during the arcs")
  end
  for _, e in ipairs(events()) do if e.kind == "end" and e.detail == "regroup" then done = true end end
until done or now() > 200
release("gather")
assert(done, "the regrouping ended")
assert(state() == "regrouped", state())
local radius = R - 0.03
log(string.format("arcs between %.1f and %.1f mm from the centre (target %.1f), angles %.0f..%.0f deg",
                  min_r * 1000, max_r * 1000, radius * 1000, min_a, max_a))
assert(math.abs(min_r - radius) < 0.002 and math.abs(max_r - radius) < 0.002, "on the arc of radius R - clearance")
assert(min_a < 10 and max_a > 350, "both halves: the arcs went all round the plate")
assert(step("eat").detail == "to_plate", "Eat starts a new cycle")
assert(robot().tool == "spoon")
