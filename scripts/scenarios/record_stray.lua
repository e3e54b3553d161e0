-- Record that a stray press cannot corrupt (issue 16 §2). After the initialization, a Record
-- press with the spoon 3 cm inside the inner edge (a stray press at the plate) would have moved
-- the fitted centre by centimetres: it is refused, its fit's rms residual far above
-- user.fit_max_rms, and the plate stays as it was. A long Record press at the edge
-- (user.clear_hold_s) clears the edge points and the radius they gave; three new edge points fit
-- the plate again, and the meal goes on.
local user = require("session.user")
user.initialize()
local sc, before = scene(), recorded()
assert(before.edge_points == 3 and before.plate_radius, "initialized")

-- the spoon level, its tip `inset` m inside the inner edge at `angle_deg`, pointing along
-- `heading_deg`, 2.5 cm above the floor (as user.record_edges holds it)
local function spoon_at_edge(angle_deg, heading_deg, inset)
  local c, R, fz = sc.plate_centre, sc.plate_radius, sc.floor_z
  local a, hd = math.rad(angle_deg), math.rad(heading_deg)
  local dir, head = { math.cos(a), math.sin(a), 0 }, { math.cos(hd), math.sin(hd), 0 }
  local r = R - inset
  user.move_along("spoon", { c[1] + (R - 0.02) * dir[1], c[2] + (R - 0.02) * dir[2], fz + 0.06 }, head, { 0, 0, 1 }, 0.002)
  user.jog_to({ c[1] + r * dir[1], c[2] + r * dir[2], fz + 0.025 }, "spoon", 0.0003)
end

spoon_at_edge(20, 20, 0.03)
local first, all = user.record()
assert(first.kind == "refused" and first.detail:find("edge point 4", 1, true)
       and first.detail:find("user.fit_max_rms", 1, true), first.kind .. ": " .. first.detail)
for _, e in ipairs(all) do assert(e.kind ~= "fitted", "a stray point refitted the plate: " .. e.detail) end
local after = recorded()
assert(after.edge_points == 3, "the stray point was not kept: " .. after.edge_points)
assert(after.plate_radius == before.plate_radius, "the radius stays")
for i = 1, 3 do assert(after.plate_centre[i] == before.plate_centre[i], "the centre stays") end

-- a long press at the edge clears the edge points (the centre press's centre stays)
spoon_at_edge(20, 20, 0)
local n = #events() + 1
press("record", 2.5)  -- user.clear_hold_s is 2 s
wait(0.05)  -- the release reaches the sequencer at the next tick
local cleared
for _, e in ipairs(events(n)) do cleared = cleared or (e.kind == "cleared" and e) end
assert(cleared, "a cleared event")
local now = recorded()
assert(now.edge_points == 0 and not now.plate_radius, "edge points and radius cleared")
assert(now.plate_centre, "the centre press's centre stays")
local fitted
for _, e in ipairs(user.record_edges(user.DEFAULT_EDGES)) do fitted = fitted or (e.kind == "fitted" and e) end
assert(fitted, "three new edge points fit the plate again")
assert(math.abs(recorded().plate_radius - sc.plate_radius) < 0.002, "radius " .. recorded().plate_radius)
user.record_mouth()
for _, name in ipairs({ "to_plate", "scoop", "to_mouth" }) do assert(step("eat").detail == name) end
