-- The short meal of the workspace sweep (scripts/sweeps/workspace.lua, docs/sweeps.md): a small
-- meal (100 mL) on whatever plate, head and Record error the sweep sets: initialize by Record,
-- 4 bites with Eat, a regroup with Gather, 4 more bites. It succeeds when every step either ends
-- where it was going or is refused with a reason before moving (a step that starts and then stops,
-- or a scenario timeout, is an error), at least 3 of the 4 bites after the regroup deliver food,
-- the safety monitor never stops the arm, and neither utensil presses the plate harder than 20 N.
-- The scoop and regroup settings are the default meal's (scripts/scenarios/default_meal.lua).
set_scene("food.volume_ml", 100)
require("session.meal_tuning")()  -- the default meal's scoop and regroup tuning (one pass); its
-- scoop reaches down for the floor, so a centre recorded too high still scoops the bottom layer
local user = require("session.user")

-- The force limit (limits.contact_force_n, docs/motion.md §5.3) at 20 N, and no utensil pressing
-- the plate harder than it.
local FORCE_LIMIT_N = 20
set_scene("limits.contact_force_n", FORCE_LIMIT_N)
expect.no_safety_stop()
expect.max_force("spoon", "plate/*", FORCE_LIMIT_N)
expect.max_force("pusher", "plate/*", FORCE_LIMIT_N)

user.initialize()

-- Presses `button` until the step `last` ends (at most `presses` steps); false and the reason when
-- a step is refused; an error for anything else (the step started, then stopped).
local function until_step(button, last, presses, what)
  for _ = 1, presses do
    local e = step(button, 120)
    if e.kind == "refused" then
      log(what .. " refused: " .. e.detail)
      return false, e.detail
    end
    if e.kind ~= "end" then error(string.format("%s: %s %s (neither reached nor refused before moving)", what, e.kind, e.detail), 0) end
    if e.detail == last then return true end
  end
  error(string.format("%s: '%s' not reached after %d presses of %s", what, last, presses, button), 0)
end

-- Four bites; how many of them delivered food.
local function bites(from)
  local delivered = 0
  for n = from, from + 3 do
    local before = food().successful
    if until_step("eat", "to_mouth", 3, "bite " .. n) then
      wait(2)
      if food().successful > before then delivered = delivered + 1 end
    end
  end
  return delivered
end

local first = bites(1)
local regrouped = until_step("gather", "regroup", 3, "regroup")
local after = bites(5)
log(string.format("short meal: %d of 4 bites delivered before the regroup (%s), %d of 4 after", first,
                  regrouped and "done" or "refused", after))
assert(after >= 3, string.format("only %d of the 4 bites after the regroup delivered food (at least 3 must)", after))
