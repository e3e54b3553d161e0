-- The plate centre recorded 8 mm too low (issue 16 §3): the user aims the pusher below the floor,
-- taps the last centimetre down (session.user) and stops where it touches; the force limit
-- (limits.contact_force_n, 40 N) stops the push within the tick, so the floor sees no more than
-- the limit (~24 N; jogged at speed and without the jog's force limit, ~180 N). The centre is
-- recorded where the pusher stopped: on the floor.
set_scene("user.record_error", { 0, 0, -0.008 })
expect.contact("pusher", "plate/floor")
expect.max_force("pusher", "plate/*", 40)
expect.no_safety_stop()
local user = require("session.user")
local events = user.record_plate_centre()
assert(events[1] and events[1].kind == "recorded", events[1] and events[1].kind)
local c = recorded().plate_centre
assert(math.abs(c[3] - scene().floor_z) < 0.002, string.format("recorded at %.4f m, the floor at %.4f m", c[3], scene().floor_z))
