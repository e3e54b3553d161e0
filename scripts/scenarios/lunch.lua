-- A short headless meal without food (the motion alone; `make demo` runs default_meal.lua): a simulated user initializes the feeding mode by
-- Record (plate centre, three edge points, mouth), eats five bites with the Eat button alone,
-- sends the spoon back once when a scoop "missed" (Gather = go back), regroups the food with
-- three Gather presses, and eats three more bites. Hold-to-move throughout: each button is held
-- until its step ends; the user waits 2 s at the mouth for each bite.
local user = require("session.user")

user.initialize()

local function bite()
  for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do
    local e = step("eat")
    assert(e.kind == "end" and e.detail == name, "expected " .. name .. " to end, got " .. e.kind .. " " .. e.detail)
  end
  wait(2)
end

for _ = 1, 5 do bite() end

-- a scoop that missed: back to the plate instead of to the mouth, then scoop again
assert(step("eat").detail == "to_plate")
assert(step("eat").detail == "scoop")
assert(step("gather").detail == "go_back")
assert(step("eat").detail == "scoop")
assert(step("eat").detail == "to_mouth")
wait(2)

-- the food has spread: regroup it (go back, to the bottom, the regrouping sequence)
for _, name in ipairs({ "go_back", "to_bottom", "regroup" }) do
  local e = step("gather", 120)
  assert(e.kind == "end" and e.detail == name, "expected " .. name .. " to end, got " .. e.kind .. " " .. e.detail)
end

for _ = 1, 3 do bite() end
log(string.format("meal over: %d bites in %.0f s", 9, now()))
