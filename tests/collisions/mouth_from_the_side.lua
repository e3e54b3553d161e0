-- The plate on the user's left at the table's front edge and the head turned 8 deg (a
-- configuration of the workspace sweep, docs/sweeps.md): the straight way from the scoop into the
-- mouth passes the pusher by the user's cheek, deeper into the head's keep-out region than at
-- either end (docs/motion.md §5.6), so every bite was refused at to_mouth (2026-12-24). to_mouth
-- then comes in from straight in front of the mouth (event "via"), and each bite reaches it.
local first = require("lib.sweep_configuration")({ radius = 0.105, centre = { 0.4, 0.2, 0.746 }, head_yaw = 0.142546,
                                                   head_xyz = { -0.104753, -0.026727, 1.232489 },
                                                   record_error = { -0.009931, -0.000377, 0.006332 } }, 2)
local fronts = 0
for _, e in ipairs(events(first)) do
  if e.kind == "via" and e.detail:find("in front of the mouth", 1, true) then fronts = fronts + 1 end
end
assert(fronts == 2, string.format("%d of 2 bites came in from in front of the mouth", fronts))
