-- Which point a Record press registers, decided by the arm's configuration (paper Section IV):
--   the spoon tip higher than user.mouth_height above the plate floor  -> "mouth" (the user's mouth)
--   the pusher (the hand's axis) within user.vertical_tolerance_deg of straight down,
--   as when pointing at the plate                                      -> "plate" (the plate centre)
--   otherwise, the spoon tip touching the plate's inner edge           -> "edge" (an edge point)
-- spoon, pusher: arm.tip("spoon"), arm.tip("pusher"); user: the scene's user settings;
-- floor_z: height of the plate floor (m). Returns the kind and the point {x, y, z} (world, m).
local record = {}

function record.classify(spoon, pusher, user, floor_z)
  if spoon.xyz[3] - floor_z > user.mouth_height then
    return "mouth", spoon.xyz
  end
  local cos_to_down = -pusher.forward[3]  -- pusher.forward is a unit vector
  if cos_to_down >= math.cos(math.rad(user.vertical_tolerance_deg)) then
    return "plate", pusher.xyz
  end
  return "edge", spoon.xyz
end

return record
