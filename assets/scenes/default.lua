-- The default scene: a seated wheelchair user facing +x, a JACO2 mounted on the right side of
-- the wheelchair, a table in front with a 10.5 cm plate on it. World frame: origin on the floor
-- below the user, z up, x forward (where the user looks), y to the user's left. Metres, radians.
-- Every field is optional (docs/conventions.md lists the defaults); unknown fields are errors.
return {
  name = "default",
  seed = 1,

  arm = {
    urdf = "assets/jaco/j2n6s300.urdf",         -- from the data folder (no "..": docs/reliability.md)
    mount = { xyz = { 0.25, -0.50, 0.72 }, rpy = { 0, 0, 0 } },  -- base on the wheelchair's right side
    -- ready pose: spoon tip 10 cm above the plate centre, pitched 31 deg nose-down as for a scoop
    home = { 2.73, 4.08, 0.95, 4.05, 1.91, 0.16 },
  },

  table = {
    size = { 0.80, 1.20, 0.03 },                  -- depth (x), width (y), thickness (m)
    top = { xyz = { 0.72, 0.0, 0.74 } },          -- centre of the top surface: front edge at x = 0.32
  },

  plate = {
    inner_radius = 0.105, rim_height = 0.035, wall_slope_deg = 15,  -- generated (engine/src/geom/plate.cpp)
    pose = { xyz = { 0.50, -0.05, 0.746 } },      -- floor top centre: table top + plate thickness
  },

  -- The arm's Cartesian limits, as on the real JACO2 (docs/motion.md lists the ranges).
  limits = { linear_speed = 0.15, angular_speed = 1.07, linear_accel = 0.64, angular_accel = 4.0 },

  -- How the user works the buttons (paper Section IV): "hold" moves only while a button is held,
  -- "toggle" starts a step on one press and stops it on the next (Section VII.B).
  user = {
    mode = "hold",
    mouth_height = 0.25,            -- Record higher than this above the plate floor: the mouth
    vertical_tolerance_deg = 20,    -- Record with the pusher pointing down within this: the plate centre
    mouth_slow_speed = 0.06, mouth_slow_radius = 0.10,  -- slower on the last 10 cm to the mouth
  },

  head = {
    mesh = "assets/head/head.obj",
    pose = { xyz = { -0.10, 0.0, 1.20 } },        -- head centre of the seated user, facing +x
    mouth = { xyz = { 0.095, 0.0, -0.045 } },     -- front of the lips, in the head frame
  },
}
