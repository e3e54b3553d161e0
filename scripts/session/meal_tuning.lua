-- The default meal's scoop and regroup tuning (docs/feeding-mode.md §6), set with set_scene by
-- every scenario that eats as the default meal does (scripts/scenarios/default_meal.lua, the
-- soak's bench/scenarios/soak.lua, the sweeps' scripts/sweeps/short_meal.lua):
--   require("session.meal_tuning")({ passes = 2 })
-- The scoop ends 0.5 mm above the recorded centre (user.scoop_clearance) to reach the food's bottom layer; the
-- regroup ploughs the food inwards (the blade's outer end 45 degrees ahead, its corner 3 mm off the
-- wall) and pushes the pile past the plate's far end into the centre; `passes` regroup passes
-- (nil: the scene's).
return function(opts)
  set_scene("user.scoop_clearance", 0.0005)
  -- The scoop rigid (docs/motion.md §5.7): at the 2.5 ms step, riding the floor, it took 26-30
  -- particles a bite instead of 19 and the default meal spilled 5.8-11.5 % at seed 1 (5 % is its
  -- limit), with any clearance, reaching speed, carrying speed, acceleration or curve tried; at
  -- 3 1/3 ms with split impulse it holds at two seeds (2.2-2.5 %, 38 particles a bite) but halves
  -- the meal's simulated time, its real-time factor with it (docs/performance.md §7).
  set_scene("user.scoop_compliant", false)
  set_scene("user.regroup_blade_angle_deg", 45)
  set_scene("user.regroup_clearance", 0.0226)
  if opts and opts.passes then set_scene("user.regroup_passes", opts.passes) end
  set_scene("user.regroup_sweep_to", 0.02)
end
