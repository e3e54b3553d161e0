return {
  name = "fuzz", seed = 3,
  plate = { inner_radius = 0.08, pose = { xyz = { 0.45, -0.10, 0.746 } } },
  limits = { linear_speed = 0.10 },
  user = { mode = "toggle", profile = "p.profile" },
  food = { volume_ml = 10 },
  viewer = { camera = "top", keys = { eat = "E" } },
}
