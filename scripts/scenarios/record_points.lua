-- Initialization by Record (paper Section III.A): the plate centre (pusher pointing down), three
-- points on the inner edge (spoon tip), the mouth (spoon above the height threshold). The circle
-- fit must find the scene's true plate centre and inner radius within 2 mm; each press must
-- have been classified as intended.
local user = require("session.user")

local kinds = {}
for _, e in ipairs(user.initialize()) do kinds[#kinds + 1] = e.kind .. ": " .. e.detail end
log(table.concat(kinds, "\n"))

local sc, rec = scene(), recorded()
assert(rec.mouth, "the mouth was recorded")
assert(rec.plate_radius, "the plate was fitted")
assert(rec.edge_points == 3, "3 edge points, got " .. rec.edge_points)
local dc = math.sqrt((rec.plate_centre[1] - sc.plate_centre[1]) ^ 2 + (rec.plate_centre[2] - sc.plate_centre[2]) ^ 2)
local dr = math.abs(rec.plate_radius - sc.plate_radius)
log(string.format("plate centre off by %.2f mm, radius off by %.2f mm", dc * 1000, dr * 1000))
assert(dc < 0.002, string.format("plate centre within 2 mm (%.2f mm)", dc * 1000))
assert(dr < 0.002, string.format("plate radius within 2 mm (%.2f mm)", dr * 1000))
assert(math.abs(rec.plate_centre[3] - sc.floor_z) < 0.005, "the floor height comes from the plate-centre record")
-- the mouth is where the spoon was: in front of the lips, above the threshold
local m = sc.mouth.xyz
assert(user.distance(rec.mouth, { m[1] + 0.05, m[2], m[3] }) < 0.002, "mouth recorded where the spoon tip was")
-- the fit is refused with fewer than 3 points: the first two edge presses said so
local refusals = 0
for _, e in ipairs(events()) do
  if e.kind == "refused" and e.detail:find("3 needed", 1, true) then refusals = refusals + 1 end
end
assert(refusals == 2, "two 'fewer than 3 points' refusals, got " .. refusals)
