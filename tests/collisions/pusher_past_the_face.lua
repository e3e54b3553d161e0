-- The plate at the table's front edge and the head turned 9 deg (a configuration of the workspace
-- sweep, docs/sweeps.md): from the mouth the straight approach to the scoop swung the pusher into
-- the user's face (a safety stop at 18.7 N, 2026-12-24). The head is a keep-out region of every
-- plan (docs/motion.md §5.6): the approach is refused before it moves, to_plate backs straight
-- out of the mouth and goes on; no step starts and then stops, and nothing presses the face.
set_scene("food.volume_ml", 100)
set_scene("plate.inner_radius", 0.08)
set_scene("plate.pose.xyz", { 0.4, 0, 0.746 })
set_scene("head.pose.rpy", { 0, 0, -0.161573 })
set_scene("head.pose.xyz", { -0.057738, -0.017033, 1.243151 })
set_scene("user.record_error", { -0.007078, -0.008022, -0.003388 })
expect.no_safety_stop()
local user = require("session.user")
user.initialize()
for _ = 1, 6 do
  local e = step("eat", 120)
  assert(e.kind == "end" or e.kind == "refused", e.kind .. ": " .. e.detail)
end
