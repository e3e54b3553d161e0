-- A large plate (13 cm inner radius) regrouped with two passes (paper Section VII.A: successive
-- gathering arcs with decreasing radii, because the utensil's width becomes small next to the
-- plate). Each pass is left arc + right arc; the second pass runs regroup_pass_step closer in.
set_scene("plate.inner_radius", 0.13)
set_scene("user.regroup_passes", 2)
set_scene("user.regroup_pass_step", 0.02)
local user = require("session.user")
user.initialize()
local sc = scene()
local c = sc.plate_centre
local fit = recorded()
assert(math.abs(fit.plate_radius - 0.13) < 0.002, "the fit found the larger plate: " .. fit.plate_radius)

assert(step("gather").detail == "go_back")
assert(step("gather").detail == "to_bottom")
hold("gather")
local radii = {}
repeat
  wait(0.01)
  local r = robot()
  if r.motion == "regroup" then
    local q = r.pusher.xyz
    local rr = math.floor(math.sqrt((q[1] - c[1]) ^ 2 + (q[2] - c[2]) ^ 2) * 200 + 0.5) / 200  -- 5 mm bins
    radii[rr] = (radii[rr] or 0) + 1
  end
  local done = false
  for _, e in ipairs(events()) do done = done or (e.kind == "end" and e.detail == "regroup") end
until done or now() > 300
release("gather")
assert(state() == "regrouped", state())
local outer, inner = fit.plate_radius - 0.03, fit.plate_radius - 0.03 - 0.02
local n_outer, n_inner = 0, 0
for rr, n in pairs(radii) do
  if math.abs(rr - outer) <= 0.003 then n_outer = n_outer + n end
  if math.abs(rr - inner) <= 0.003 then n_inner = n_inner + n end
end
log(string.format("ticks on the %.0f mm arcs: %d, on the %.0f mm arcs: %d", outer * 1000, n_outer, inner * 1000, n_inner))
assert(n_outer > 100 and n_inner > 100, "both passes ran")
