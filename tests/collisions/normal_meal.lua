-- A normal meal in the default scene with the paper's 350 mL of food, the scoop reaching the
-- food's bottom layer: initialization, three bites, a regrouping. Nothing of the arm or the
-- tool holder may touch the head, no utensil may press the mouth above 2 N, the safety monitor
-- must never stop the arm, the pusher must stay off the table, the spoon goes into the food
-- while scooping without pressing the plate, and the three bites deliver food. (The spoon rides
-- on the food's bottom layer: it does not touch the floor itself.)
set_scene("food.volume_ml", 350)
set_scene("user.scoop_clearance", 0.0005)  -- as the default meal: 3.6 mm above the floor
expect.contact("spoon", "food", { during = "scoop" })
expect.max_force("spoon", "plate/*", 20)
expect.food_delivered_at_least(60)
-- The spill of three bites is chaotic (the meal's is judged over seeds, `feedsim bench --only
-- fidelity`): over seeds 1-8 it was 0.55-1.51 % (mean 0.94 %) once a compliant contact's spring
-- was shared among its points (2026-12-24), 0.48-0.92 % before; this bound catches a gross change.
expect.max_spilled(0.02)
expect.min_successful_bites(1)
expect.no_contact("j2n6s300_*", "head")
expect.no_contact("tool_holder", "head")
expect.max_force("spoon", "head/mouth", 2)
expect.max_force("spoon", "head/face", 10)
expect.no_contact("pusher", "table")
expect.no_safety_stop()
local user = require("session.user")
user.initialize()
for _ = 1, 3 do
  for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do assert(step("eat").detail == name) end
  wait(1)
end
for _, name in ipairs({ "go_back", "to_bottom", "regroup" }) do assert(step("gather", 120).detail == name) end
-- Each scoop that delivered is one bite at the mouth (docs/report.md, `pace`).
local f = food()
assert(f.at_mouth == f.successful, string.format("%d bites at the mouth, %d successful scoops", f.at_mouth, f.successful))
