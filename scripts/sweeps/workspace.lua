-- The workspace sweep of issue 16 (docs/sweeps.md §7): the short meal (short_meal.lua) with the
-- plate anywhere on the table the arm reaches, of each of the three sizes, the user's head moved and
-- turned, and the plate centre recorded off the true one.
--   feedsim sweep scripts/sweeps/workspace.lua --out build/workspace        (108 runs)
--   feedsim sweep scripts/sweeps/workspace.lua --sample 12 --out build/ws12 (a first look)
-- Plate centres: a 6 x 6 grid, x 0.40..0.65 m (the table's front edge is at 0.32 m; beyond 0.65 the
-- simulated user cannot initialize: the reach map of scripts/sweeps/reach.lua, docs/sweeps.md §7),
-- y -0.30..0.20 m (the arm's base is at y = -0.50, the user at y = 0); z on the table top plus
-- the plate's 6 mm floor. Each grid point gets one
-- draw of the head's pose (±5 cm about (-0.10, 0, 1.20), yaw ±15°) and of the Record error of
-- the plate centre (±1 cm on each axis).
local xs = { 0.40, 0.45, 0.50, 0.55, 0.60, 0.65 }
local ys = { -0.30, -0.20, -0.10, 0.00, 0.10, 0.20 }
local centres = {}
for _, x in ipairs(xs) do
  for _, y in ipairs(ys) do centres[#centres + 1] = { x, y, 0.746 } end
end

return {
  scenario = "short_meal.lua",
  seeds = { 1 },
  grid = {
    ["plate.pose.xyz"] = centres,
    ["plate.inner_radius"] = { 0.08, 0.105, 0.13 },
  },
  random = {
    n = 1,
    seed = 16,
    fields = {
      ["head.pose.xyz"] = { lo = { -0.15, -0.05, 1.15 }, hi = { -0.05, 0.05, 1.25 } },
      ["head.pose.rpy"] = { lo = { 0, 0, -0.2618 }, hi = { 0, 0, 0.2618 } },
      ["user.record_error"] = { lo = { -0.01, -0.01, -0.01 }, hi = { 0.01, 0.01, 0.01 } },
    },
  },
}
