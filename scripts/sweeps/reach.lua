-- Where on the table the simulated user can initialize (initialize.lua: the centre press, the
-- default edge points, the mouth) with the default head and plate size: a 5 cm grid over the
-- table in front of the arm (docs/sweeps.md §7). The workspace sweep's plate centres lie where
-- this succeeds.
--   feedsim sweep scripts/sweeps/reach.lua --out build/reach
local centres = {}
for ix = 0, 7 do
  for iy = 0, 12 do centres[#centres + 1] = { 0.40 + 0.05 * ix, -0.35 + 0.05 * iy, 0.746 } end
end
return {
  scenario = "initialize.lua",
  seeds = { 1 },
  grid = { ["plate.pose.xyz"] = centres },
}
