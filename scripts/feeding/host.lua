-- What the sequencer needs from its host besides the arm (engine/src/session/feeding_bindings.cpp):
--   host.emit(kind, detail)      report an event (kinds: docs/feeding-mode.md)
--   host.now() -> s              simulated time
--   host.set_state(name)         the sequencer's state, as reported in traces and sessions
--   host.config() -> table       the scene fields marked for the sequencer (docs/conventions.md §9.2,
--                                column "sequencer": user.* and limits.* by their last name part), table_z,
--                                scoop_start_height, scoop_speed, motion_limit_share, and
--                                profile = {mouth, mouth_rpy, plate_centre, plate_radius, file}
--   host.set_record{mouth, mouth_rpy, plate_centre, plate_radius, edge_points} -> true | false, why
--                                keep the recorded points; saves the user profile when the scene names one
--   host.fit_circle(points) -> {centre, radius, rms} | nil, why   least-squares circle (Section III.A.3)
--   host.scoop_heading(at, mouth) -> deg     default scoop heading at `at` (docs/motion.md)
--   host.bottom_angle(centre, mouth) -> deg  the plate edge's point towards the user
--   host.regroup_direction(centre, mouth, left) -> "ccw" | "cw"  sweep of the user's left/right half
--   host.traceback(co, msg) -> msg with the coroutine's stack traceback
return {
  emit = feeding_emit,
  now = feeding_now,
  set_state = feeding_set_state,
  config = feeding_config,
  set_record = feeding_set_record,
  fit_circle = feeding_fit_circle,
  scoop_heading = feeding_scoop_heading,
  bottom_angle = feeding_bottom_angle,
  regroup_direction = feeding_regroup_direction,
  traceback = feeding_traceback,
}
