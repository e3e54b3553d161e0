-- The head sits 4 cm closer to the plate than when the mouth was recorded (the profile holds
-- the old mouth): bringing the spoon to the mouth would push into the face, so the safety monitor
-- must stop the arm during to_mouth, and the step ends as stopped.
set_scene("user.profile", "profiles/default.profile")
set_scene("head.pose.xyz", { -0.06, 0.0, 1.20 })
expect.safety_stop()
expect.no_contact("j2n6s300_*", "head")
assert(recorded().mouth, "mouth from the profile")
for _, name in ipairs({ "to_plate", "scoop" }) do assert(step("eat").detail == name) end
local e = step("eat")
assert(e.kind == "stopped" and e.detail:find("to_mouth: safety stop", 1, true), e.kind .. " " .. e.detail)
