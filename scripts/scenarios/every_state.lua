-- Eat and Gather from every position of the state table (issue 16 §1) on the default plate:
-- each press reaches its step (or is refused with a reason before anything moves), and neither
-- utensil strikes the plate.
expect.max_force("pusher", "plate/*", 20)
expect.max_force("spoon", "plate/*", 20)
expect.no_safety_stop()
local user = require("session.user")
user.initialize()
local function go(button, name)
  local e = step(button, 120)
  log(string.format("%-8s %-7s -> %s %s", state(), button, e.kind, e.detail))
  assert(e.kind == "end" and e.detail == name, button .. ": expected " .. name .. ", got " .. e.kind .. " " .. e.detail)
end
-- from at_mouth (via a whole cycle), at_plate, scooped
go("eat", "to_plate"); go("eat", "scoop"); go("eat", "to_mouth")      -- idle -> at_plate -> scooped -> at_mouth
go("gather", "go_back")                                                -- at_mouth -> at_plate
go("gather", "to_bottom")                                              -- at_plate (gather 2) -> at_bottom
go("eat", "to_plate")                                                  -- at_bottom -> at_plate
go("gather", "go_back")                                                -- at_plate (gather 1) -> at_plate
go("eat", "scoop")                                                     -- at_plate -> scooped
go("gather", "go_back")                                                -- scooped -> at_plate
go("eat", "scoop"); go("eat", "to_mouth")
go("gather", "go_back"); go("gather", "to_bottom"); go("gather", "regroup")  -- -> regrouped
go("gather", "go_back")                                                -- regrouped -> at_plate
go("gather", "to_bottom"); go("gather", "regroup")
go("eat", "to_plate")                                                  -- regrouped -> at_plate
go("eat", "scoop"); go("eat", "to_mouth")
