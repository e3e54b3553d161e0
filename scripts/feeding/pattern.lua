-- Where each eating cycle scoops (paper Section III.B, Fig. 2): every cycle moves the target
-- sideways relative to the utensil, so the next scoop finds food the last one pushed aside.
-- Targets are offsets from the plate centre in the utensil's frame: `b` sideways, `a` along the
-- scoop heading, on a grid of `spacing`. A row is swept sideways from the middle out
-- (0, +1, -1, +2, -2, ...), then the next row (a = 0, -1, +1, -2, ...), so the pattern covers the
-- plate; every scoop (from a to a + scoop length) stays `margin` inside the inner radius.
local pattern = {}

-- 0, +1, -1, +2, -2, ... up to +-n
local function middle_out(n)
  local out = { 0 }
  for k = 1, n do
    out[#out + 1] = k
    out[#out + 1] = -k
  end
  return out
end

-- The targets for a plate of `radius` (m) with scoops `scoop_length` long (m, user.scoop_length,
-- as host.config() gives it), as a list of { sideways = b, forward = a } offsets (m).
function pattern.offsets(radius, spacing, margin, scoop_length)
  local usable = radius - margin
  local n = math.floor(usable / spacing)
  local out = {}
  for _, i in ipairs(middle_out(n)) do
    for _, j in ipairs(middle_out(n)) do
      local a, b = i * spacing, j * spacing
      if math.sqrt(a * a + b * b) <= usable and math.sqrt((a + scoop_length) ^ 2 + b * b) <= usable then
        out[#out + 1] = { forward = a, sideways = b }
      end
    end
  end
  if #out == 0 then out[1] = { forward = 0, sideways = 0 } end
  return out
end

-- The world point of offset `o` about `centre` (at the scoop's start height `z`) for a scoop
-- heading of `heading_deg`.
function pattern.point(centre, z, heading_deg, o)
  local h = math.rad(heading_deg)
  local fx, fy = math.cos(h), math.sin(h)  -- forward
  local sx, sy = -fy, fx                   -- sideways (left of the heading)
  return { centre[1] + o.forward * fx + o.sideways * sx, centre[2] + o.forward * fy + o.sideways * sy, z }
end

return pattern
