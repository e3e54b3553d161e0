-- The default meal's scoop and regroup tuning (docs/feeding-mode.md §6), set with set_scene by
-- every scenario that eats as the default meal does (scripts/scenarios/default_meal.lua, the
-- soak's bench/scenarios/soak.lua, the sweeps' scripts/sweeps/short_meal.lua):
--   require("session.meal_tuning")({ passes = 2 })
-- The scoop reaches down for the plate floor and scrapes it (user.scoop_compliant, its curve ending
-- at the recorded centre: user.scoop_clearance 0; docs/motion.md §5.7); the regroup ploughs the
-- food inwards (the blade's outer end 45 degrees ahead, its corner 3 mm off the wall) and pushes
-- the pile past the plate's far end into the centre; `passes` regroup passes (nil: the scene's).
return function(opts)
  -- Until 2026-12-25 the scoop was rigid, 0.5 mm above the recorded centre: with the spoon's bowl
  -- as drawn (its walls' inner faces had been 0.25 mm in: docs/performance.md §4) that meal spilled
  -- 7.4 % over 8 seeds (5 % is its limit), at 1 mm 7.0 %, and 7.1 % with a 4 mm deep scoop.
  set_scene("user.scoop_clearance", 0.0)
  set_scene("user.scoop_compliant", true)
  set_scene("user.regroup_blade_angle_deg", 45)
  set_scene("user.regroup_clearance", 0.0226)
  if opts and opts.passes then set_scene("user.regroup_passes", opts.passes) end
  set_scene("user.regroup_sweep_to", 0.02)
end
