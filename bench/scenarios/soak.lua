-- One meal of the soak (`feedsim bench --only soak`, docs/reliability.md §4): the default meal's
-- food (350 mL) and scoop, the plate and the mouth from the recorded profile (bite.profile), and
-- a user who uses every button a long session sees: bites held to their end, a pause on the way
-- to the mouth (Eat released, then held again), a go-back from the way to the mouth (Gather),
-- regroups when the centre runs low, a refused Record while the arm moves, and waits of 1 to 3 s
-- at the mouth. The meal ends when at most 10 % of the food is left on the plate (or after
-- MAX_BITES); the soak runs such meals one after another in one process, each with its own seed
-- and a full plate, until its simulated time is up.
set_scene("user.profile", "bite.profile")
set_scene("food.volume_ml", 350)
require("session.meal_tuning")({ passes = 2 })  -- the scoop and regroup tuning (twice)

local MAX_BITES = 120
local SPOONFUL = 60   -- particles in the central third below which the user regroups (as the default meal)
local MEAGRE = 8      -- two bites in a row bringing fewer: regroup

local function central_count()
  local f = food()
  return f.central * f.on_plate
end

-- Holds `button` until step `name` ends (a pause or a refusal on the way is the caller's).
local function expect_end(button, name, timeout)
  local e = step(button, timeout)
  assert(e.kind == "end" and e.detail == name, "expected " .. name .. " to end, got " .. e.kind .. " " .. e.detail)
end

-- to_plate with Record pressed on the way: refused, the step goes on.
local function to_plate_with_a_refusal()
  local first = #events() + 1
  hold("eat")
  wait_event("start", 5, "to_plate", first)
  wait(0.5)
  press("record")
  local e = wait_event({ "end", "stopped" }, 60, "to_plate", first)
  release("eat")
  assert(e.kind == "end", "to_plate: " .. e.kind .. " " .. e.detail)
  local refused = false
  for _, ev in ipairs(events(first)) do refused = refused or (ev.kind == "refused" and ev.detail:find("Record", 1, true) ~= nil) end
  assert(refused, "Record while moving was not refused")
end

-- to_mouth released on the way (a pause), then held again to its end.
local function to_mouth_with_a_pause()
  local first = #events() + 1
  hold("eat")
  wait_event("start", 5, "to_mouth", first)
  wait(0.8)
  release("eat")
  wait_event("pause", 2, "to_mouth", first)
  wait(1.5)
  expect_end("eat", "to_mouth", 60)
end

-- to_mouth interrupted by Gather (go_back to the plate), then scoop and to_mouth again.
local function to_mouth_with_a_go_back()
  local first = #events() + 1
  hold("eat")
  wait_event("start", 5, "to_mouth", first)
  wait(1.0)
  local e = step("gather")
  release("eat")
  assert(e.kind == "end" and e.detail == "go_back", "go_back: " .. e.kind .. " " .. e.detail)
  expect_end("eat", "scoop", 60)
  expect_end("eat", "to_mouth", 60)
end

local function regroup()
  for _, name in ipairs({ "go_back", "to_bottom", "regroup" }) do expect_end("gather", name, 120) end
end

wait(1)
local meagre, regroups = 0, 0
for n = 1, MAX_BITES do
  local f = food()
  if f.on_plate <= 0.10 * f.initial then break end
  if central_count() < SPOONFUL or meagre >= 2 then
    regroup()
    regroups, meagre = regroups + 1, 0
  end
  local before = f.delivered
  if n % 5 == 2 then to_plate_with_a_refusal() else expect_end("eat", "to_plate", 60) end
  expect_end("eat", "scoop", 60)
  if n % 7 == 3 then
    to_mouth_with_a_pause()
  elseif n % 7 == 5 then
    to_mouth_with_a_go_back()
  else
    expect_end("eat", "to_mouth", 60)
  end
  wait(1 + n % 3)
  f = food()
  meagre = f.delivered - before < MEAGRE and meagre + 1 or 0
end
local f = food()
log(string.format("meal over: %d of %d particles eaten in %d bites (%d regroupings), %.0f s", f.delivered, f.initial,
                  f.bites, regroups, now()))
