-- The plate centre is recorded 1.5 cm off (no edge points, so no fit corrects it; the radius
-- comes from a profile): scoops land off-centre, but the spoon must not hit the rim hard.
set_scene("user.profile", "profiles/offset_plate.profile")
expect.max_force("spoon", "plate/rim", 5)
expect.no_safety_stop()
assert(recorded().plate_radius and recorded().mouth)
for _ = 1, 3 do
  for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do assert(step("eat").detail == name) end
end
