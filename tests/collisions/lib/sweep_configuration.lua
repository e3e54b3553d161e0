-- A configuration of the workspace sweep (docs/sweeps.md) as a collision regression: 100 mL of
-- food, its plate (`radius`, `centre`), head (`head_xyz`, `head_yaw`) and Record error set; no
-- safety stop and no pusher on the head; the simulated user's initialization, then `bites` eating
-- cycles whose every step must end where it was going. Returns the number of the first event
-- after the initialization. Shared by mouth_from_the_side.lua and pusher_along_the_face.lua.
return function(c, bites)
  set_scene("food.volume_ml", 100)
  set_scene("plate.inner_radius", c.radius)
  set_scene("plate.pose.xyz", c.centre)
  set_scene("head.pose.rpy", { 0, 0, c.head_yaw })
  set_scene("head.pose.xyz", c.head_xyz)
  set_scene("user.record_error", c.record_error)
  expect.no_safety_stop()
  expect.no_contact("pusher", "head*")
  require("session.user").initialize()
  local first = #events() + 1
  for bite = 1, bites do
    for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do
      local e = step("eat", 120)
      assert(e.kind == "end" and e.detail == name, string.format("bite %d: %s %s", bite, e.kind, e.detail))
    end
  end
  return first
end
