-- The plate was moved 3 cm to the user's left after the last session (the profile still holds
-- the old centre): the scoops land 3 cm off, next to the wall, and the spoon must neither press
-- the plate hard nor trigger a safety stop.
set_scene("user.profile", "profiles/default.profile")
set_scene("plate.pose.xyz", { 0.50, -0.02, 0.746 })
expect.max_force("spoon", "plate/*", 5)
expect.no_contact("j2n6s300_*", "plate")
expect.no_safety_stop()
for _ = 1, 3 do
  for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do assert(step("eat").detail == name) end
end
