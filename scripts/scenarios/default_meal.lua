-- The default meal (`make demo`): the paper's 1.5 cups of oatmeal (350 mL, 1,857 particles)
-- eaten by a simulated user who initializes the feeding mode with Record (plate centre, three
-- edge points, mouth) and then presses only Eat, one step per press, held until the step ends
-- (hold-to-move), waiting 2 s at the mouth for each bite. When the centre of the plate runs low
-- (less food there than about three spoonfuls) or two bites in a row brought almost nothing, three Gather
-- presses regroup the food from the edge; after a regroup that brought almost nothing into the
-- centre the user eats on (the scoop pattern goes on outwards) until a bite brings food again.
-- The meal ends when at most 10 % of the food is left (on the plate or the spoon), or after
-- MAX_BITES. The scoop reaches down for the floor and scrapes it (user.scoop_compliant,
-- user.scoop_clearance 0). The regroup (docs/feeding-mode.md §6) ploughs the food inwards (the
-- blade's outer end 45° ahead, its corner 3 mm off the wall), twice (the second pass 1.5 cm
-- further in), and pushes the pile left past the plate's far end into the centre.
set_scene("food.volume_ml", 350)
require("session.meal_tuning")({ passes = 2 })  -- the scoop and regroup tuning (twice)
local user = require("session.user")

local MAX_BITES = 120
local SPOONFUL = 60   -- particles: below this in the central third (about three spoonfuls), the user regroups
local MEAGRE = 8      -- particles: two bites in a row below this, the user regroups

expect.no_safety_stop()
expect.no_contact("j2n6s300_*", "head")
expect.max_force("spoon", "head/mouth", 2)
expect.max_spilled(0.05)
expect.max_left(0.10)
expect.min_successful_bites(0.80)
-- The utensils never strike the plate: the spoon rides on the food, the pusher's corner clears the wall.
expect.max_force("spoon", "plate/*", 20)
expect.max_force("pusher", "plate/*", 20)

user.initialize()

local function central_count()
  local f = food()
  return f.central * f.on_plate
end

-- Presses `button` once per step in `names`, each held until its step ends.
local function steps(button, names, timeout)
  for _, name in ipairs(names) do
    local e = step(button, timeout)
    assert(e.kind == "end" and e.detail == name, "expected " .. name .. " to end, got " .. e.kind .. " " .. e.detail)
  end
end

local function bite()
  steps("eat", { "to_plate", "scoop", "to_mouth" }, 60)
  wait(2)
end

local function regroup() steps("gather", { "go_back", "to_bottom", "regroup" }, 120) end

-- futile: the last regroup brought fewer than MEAGRE particles into the centre. Regrouping again
-- would only start the scoop pattern at the centre again (docs/feeding-mode.md §6), where there is
-- nothing: the food left lies further out, where the pattern's later scoops reach.
local regroups, meagre, futile = 0, 0, false
for n = 1, MAX_BITES do
  local f = food()
  if f.initial - f.delivered - f.spilled <= 0.10 * f.initial then break end  -- as expect.max_left counts
  if not futile and (central_count() < SPOONFUL or meagre >= 2) then
    local centre = central_count()
    regroup()
    regroups, meagre = regroups + 1, 0
    futile = central_count() - centre < MEAGRE
  end
  local before = food().delivered
  bite()
  f = food()
  meagre = f.delivered - before < MEAGRE and meagre + 1 or 0
  if meagre == 0 then futile = false end
  log(string.format("bite %d: %d particles (%d eaten, %d on the plate, %.0f in the centre, %d spilled, %d awake)", n,
                    f.delivered - before, f.delivered, f.on_plate, central_count(), f.spilled, f.awake))
end
local f = food()
log(string.format("meal over: %d of %d particles eaten in %d bites (%d regroupings), %.0f s", f.delivered, f.initial,
                  f.bites, regroups, now()))
