-- One bite for `feedsim bench` (the scaling sweep and the contact figures): the mouth and the
-- plate come from a recorded profile (bite.profile, as the default meal's user.initialize()
-- records them), so there is no initialization. The arm holds over the settled heap for 1 s
-- (state "idle"), Eat runs to_plate, scoop and to_mouth, one step a press, and the spoon rests
-- 1 s at the mouth. The food's amount comes from `feedsim bench` (food.volume_ml); the scoop
-- reaches the bottom layer as in the default meal.
set_scene("user.profile", "bite.profile")
set_scene("user.scoop_clearance", 0.0005)
wait(1)
for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do
  local e = step("eat")
  assert(e.kind == "end" and e.detail == name, "expected " .. name .. " to end, got " .. e.kind .. " " .. e.detail)
end
wait(1)
