-- The 13 cm plate on the user's left (a configuration of the workspace sweep, docs/sweeps.md):
-- the mouth is recorded with the pusher's blade a few millimetres beside the face, and the first
-- to_plate's straight approach slid it onto the face without going deeper into the head's
-- ellipsoid: 73 N, a safety stop (2026-12-24). Every plan now also keeps the tools' points at
-- least 1 cm from the head mesh, or no nearer than at either end (docs/motion.md §5.6): the
-- approach is refused before it moves, to_plate backs out of the mouth first, and the bites go on.
require("lib.sweep_configuration")({ radius = 0.13, centre = { 0.6, 0.2, 0.746 }, head_yaw = 0.013172,
                                     head_xyz = { -0.082969, 0.016121, 1.170022 },
                                     record_error = { 0.005041, 0.008873, -0.000871 } }, 2)
