-- The arm interface of the feeding sequencer: the engine's arm_* bindings gathered in one table
-- (engine/src/session/arm_bindings.cpp). Motions answer true, or false and the refusal message.
--   arm.move_to{tool = "spoon"|"pusher", xyz = {x, y, z}, rpy = {r, p, y}?, speed = m/s?}
--   arm.scoop{at = {x, y, z}, heading_deg = deg, speed = m/s?, approach_speed = m/s?, approach_only = bool?}
--                                                                     -- eq. 9, then a straight lift
--   arm.regroup({centre = {x, y, z}, radius = m, start_deg = deg, direction = "ccw"|"cw", speed = m/s?,
--               approach_speed = m/s?, approach_only = bool?, sweep_to = m?, sweep_from = m?}, ...)
--                                    -- eqs. 10-11 (no approach when already at the start); with sweep_to, then the
--                                    -- pile past the arc's end pushed in, the blade facing the centre, from
--                                    -- sweep_from (0.095) to sweep_to m from the centre; several arcs (one table
--                                    -- each) run one after another and are checked whole before the first moves
--   arm.jog{v = {..}?, w = {..}?, frame = "tool"|"world"?}            -- zero twist: hold
--   arm.pause(), arm.resume(), arm.stop(reason?)
--   arm.busy(), arm.paused(), arm.state()                              -- "approach", "scoop", ..., "hold"
--   arm.at_rest()                                                      -- nothing moves (idle, or paused and stopped)
--   arm.stop_reason() -> why the last motion ended early, or nil;  arm.base() -> {x, y, z} of the arm's base
--   arm.tip(tool?) -> {xyz = {..}, forward = {..}, up = {..}, rpy = {..}}  (world frame, m, rad)
return {
  move_to = arm_move_to,
  scoop = arm_scoop,
  regroup = arm_regroup,
  jog = arm_jog,
  pause = arm_pause,
  resume = arm_resume,
  stop = arm_stop,
  busy = arm_busy,
  paused = arm_paused,
  state = arm_state,
  tip = arm_tip,
  stop_reason = arm_stop_reason,
  base = arm_base,
  at_rest = arm_at_rest,
}
