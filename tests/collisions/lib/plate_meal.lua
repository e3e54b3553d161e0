-- A meal on a plate of inner radius `radius` (m): the fit must find it; two bites and a
-- regrouping run without the arm touching the head, without a safety stop, and with the pusher
-- off the table. Shared by small_plate.lua and large_plate.lua.
return function(radius)
  set_scene("plate.inner_radius", radius)
  expect.no_contact("j2n6s300_*", "head")
  expect.no_contact("tool_holder", "head")
  expect.no_contact("pusher", "table")
  expect.no_safety_stop()
  local user = require("session.user")
  user.initialize()
  assert(math.abs(recorded().plate_radius - radius) < 0.002, "fitted radius " .. recorded().plate_radius)
  for _ = 1, 2 do
    for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do assert(step("eat").detail == name) end
  end
  for _, name in ipairs({ "go_back", "to_bottom", "regroup" }) do assert(step("gather", 120).detail == name) end
end
