-- The steps the buttons run (paper Section III.B-C), one function each. A step runs as a
-- coroutine the sequencer resumes once per control tick; it queues its motions on the arm and
-- yields while they run (or while the step is paused), and returns true when done, or false and
-- why (a motion refused or stopped early). `seq` is the sequencer (sequencer.lua): its
-- config, plate, mouth and pattern.
local arm = require("feeding.arm")
local host = require("feeding.host")
local pattern = require("feeding.pattern")
local vec = require("feeding.vec")

local steps = {}

-- Queues nothing itself: waits for the motion just queued (ok, why = the arm's answer) to end.
-- While the step is paused the arm holds, and no new motion is queued.
local function follow(seq, ok, why)
  if not ok then return false, why end
  seq.moved = true
  repeat
    coroutine.yield()
  until not arm.busy() and not seq.paused
  local reason = arm.stop_reason()
  if reason then return false, reason end
  return true
end

-- The plate centre at the scoop's start height, and the scoop heading used for every target.
local function scoop_frame(seq)
  local c = seq.plate.centre
  local heading = host.scoop_heading(c, seq.mouth.xyz)
  return c, seq.plate.floor_z + seq.config.scoop_start_height, heading
end

-- Tool tips lower than this above the plate floor, over the plate (out to 3 cm past its inner
-- edge), make the hand rise first: the straight move to the scoop turns the wrist, and from low
-- over the plate it swept the other tool through the wall (the pusher at the bottom, then Eat:
-- ~218 N on the wall, ~134 N on the rim). The regroup's own lift leaves the pusher this high.
local CLEAR_OF_PLATE, OVER_PLATE = 0.05, 0.03  -- m

-- Up first when a tool tip is low over the plate: the hand translated straight up (a via pose)
-- until both tips are CLEAR_OF_PLATE above the floor; nothing otherwise.
local function lift_clear(seq)
  local c = seq.plate.centre
  local r = (seq.plate.radius or seq.config.scoop_margin + 2 * seq.config.scoop_spacing) + OVER_PLATE
  local rise = 0
  for _, tool in ipairs({ "spoon", "pusher" }) do
    local p = arm.tip(tool).xyz
    if math.sqrt((p[1] - c[1]) ^ 2 + (p[2] - c[2]) ^ 2) < r then
      rise = math.max(rise, seq.plate.floor_z + CLEAR_OF_PLATE - p[3])
    end
  end
  if rise <= 0.002 then return true end
  local spoon = arm.tip("spoon").xyz
  host.emit("via", string.format("%.1f cm straight up, clear of the plate", rise * 100))
  return follow(seq, arm.move_to{ tool = "spoon", xyz = { spoon[1], spoon[2], spoon[3] + rise }, speed = seq.config.move_speed })
end

-- The next target of the pattern whose approach the arm can follow from where it is, queued;
-- every target out of reach is skipped (event "skipped"). Returns true, or false and the first
-- target's reason.
local function approach_next_target(seq)
  local centre, z, heading = scoop_frame(seq)
  local targets = pattern.offsets(seq.plate.radius or seq.config.scoop_margin + 2 * seq.config.scoop_spacing,
                                  seq.config.scoop_spacing, seq.config.scoop_margin, seq.config.scoop_length)
  local first
  for _ = 1, #targets do
    seq.cycle_target = seq.cycle_target % #targets + 1
    local at = pattern.point(centre, z, heading, targets[seq.cycle_target])
    local planned, why = arm.scoop{ at = at, heading_deg = heading, approach_only = true,
                                    depth = seq.config.scoop_depth, length = seq.config.scoop_length,
                                    approach_speed = seq.config.move_speed }
    if planned then
      seq.target = { at = at, heading_deg = heading }
      return true
    end
    first = first or why
    host.emit("skipped", string.format("scoop target %d %s: %s", seq.cycle_target, vec.text(at), why))
  end
  return false, string.format("all %d targets of the pattern refused (the first: %s)", #targets, first)
end

-- At the mouth, when no scoop target can be reached from there (every way there would take a
-- tool into the user's head, say): the spoon straight back out, its orientation kept, by
-- mouth_slow_radius towards the plate centre, else straight up (a via pose, event "via"). False
-- when the spoon is not at the mouth, or both ways are refused too.
local function back_from_mouth(seq)
  local m, cfg = seq.mouth, seq.config
  local tip = arm.tip("spoon").xyz
  if not m or vec.dist(tip, m.xyz) > cfg.mouth_slow_radius + 0.01 then return false end
  for _, way in ipairs({ vec.sub(seq.plate.centre, tip), { 0, 0, 1 } }) do
    local d = vec.norm(way)
    if d > 1e-6 then
      local planned, why = arm.move_to{ tool = "spoon", xyz = vec.add(tip, vec.scale(way, cfg.mouth_slow_radius / d)),
                                        speed = cfg.mouth_slow_speed }
      if planned then
        host.emit("via", string.format("%.0f cm straight back from the mouth", cfg.mouth_slow_radius * 100))
        return follow(seq, planned, why)
      end
    end
  end
  return false
end

-- Step 1 of the eating cycle (and Gather's "go back"): the spoon to the next target of the
-- sideways pattern that it can reach, ready to scoop. First, a tool tip low over the plate
-- lifts clear of it; when no target can be reached from where the arm is (the straight move
-- would flip its configuration, leave its reach or take a tool into the user's head), from the
-- mouth it first backs straight out (back_from_mouth), and else it goes through its home pose
-- (a via pose, event "via"), and tries again from there.
function steps.to_plate(seq)
  local ok, why = lift_clear(seq)
  if not ok then return false, why end
  local found, none = approach_next_target(seq)
  if found then return follow(seq, true) end
  if back_from_mouth(seq) then
    found, none = approach_next_target(seq)
    if found then return follow(seq, true) end
  end
  local home = seq.home
  if home and vec.dist(arm.tip("spoon").xyz, home.xyz) > 0.01 then
    host.emit("via", "home pose: no scoop target within reach from here")
    ok, why = follow(seq, arm.move_to{ tool = "spoon", xyz = home.xyz, rpy = home.rpy, speed = seq.config.move_speed })
    if not ok then return false, "no scoop target within reach, and the way to the home pose is blocked: " .. why end
    found, none = approach_next_target(seq)
    if found then return follow(seq, true) end
  end
  return false, "no scoop target within reach: " .. none
    .. "; jog the arm nearer its home pose or the plate nearer the arm, then press Eat again"
end

-- Step 2: the scoop (eq. 9, interrupted where the spoon is level, then a straight lift).
function steps.scoop(seq)
  local t = seq.target
  if not t then return false, "no scoop target: go to the plate first" end
  return follow(seq, arm.scoop{ at = t.at, heading_deg = t.heading_deg, speed = seq.config.scoop_speed, compliant = seq.config.scoop_compliant,
                                depth = seq.config.scoop_depth, length = seq.config.scoop_length,
                                approach_speed = seq.config.move_speed })
end

-- The spoon tip's x axis in the recorded mouth pose: the side of the bowl that faces the lips
-- (world; rpy as URDF: R = Rz(y) Ry(p) Rx(r)).
local function into_mouth(m)
  local p, y = m.rpy[2], m.rpy[3]
  return { math.cos(y) * math.cos(p), math.sin(y) * math.cos(p), -math.sin(p) }
end

-- Step 3: to the recorded mouth; the last mouth_slow_radius at mouth_slow_speed, from an entry
-- point on the straight line from the spoon to the mouth. Both legs are checked together before
-- the first moves (check_only), so that the step is refused whole. Where that way is refused (it
-- would pass a tool through the user's head, say: coming in from the side, the pusher passes the
-- cheek), the entry is straight in front of the mouth instead, the last leg along the bowl's
-- facing side (event "via"); refused when both are.
function steps.to_mouth(seq)
  local m, cfg = seq.mouth, seq.config
  local tip = arm.tip("spoon").xyz
  local d = vec.dist(tip, m.xyz)
  if d > cfg.mouth_slow_radius + 0.005 then
    local line = vec.add(m.xyz, vec.scale(vec.sub(tip, m.xyz), cfg.mouth_slow_radius / d))
    local candidates = { line }
    if m.rpy then candidates[2] = vec.sub(m.xyz, vec.scale(into_mouth(m), cfg.mouth_slow_radius)) end
    local entry, why_not
    for k, candidate in ipairs(candidates) do
      local can, why = arm.move_to{ tool = "spoon", xyz = m.xyz, rpy = m.rpy, via = { xyz = candidate }, check_only = true }
      if can then
        entry = candidate
        if k == 2 then host.emit("via", string.format("%.0f cm in front of the mouth: the straight way is refused", cfg.mouth_slow_radius * 100)) end
        break
      end
      why_not = why_not or why
    end
    if not entry then return false, why_not end
    local ok, why = follow(seq, arm.move_to{ tool = "spoon", xyz = entry, rpy = m.rpy, speed = cfg.move_speed })
    if not ok then return false, why end
  end
  return follow(seq, arm.move_to{ tool = "spoon", xyz = m.xyz, rpy = m.rpy, speed = cfg.mouth_slow_speed })
end

-- Gather's first press: "go back" to the plate, ready to scoop again. A step it interrupts
-- first slows to a stop along its own path (as a release would), then is dropped.
function steps.go_back(seq)
  if arm.busy() then
    arm.pause()
    repeat coroutine.yield() until arm.at_rest()
    arm.stop("interrupted by Gather")
  end
  if not seq.paused then arm.resume() end  -- else the next motion starts paused, as the user wants
  return steps.to_plate(seq)
end

local SWEEP_WALL_GAP = 0.01  -- m: the inward push starts this far inside the inner radius
local MIN_REGROUP_RADIUS = 0.02  -- m: no regroup arc on a smaller radius

-- One regroup arc's fields (arm.regroup) for pass `pass` (1 = along the inner edge) on the user's
-- left or right half; `sweep`: then the inward push (user.regroup_sweep_to). Nil and why when the
-- pass's radius is too small.
local function arc(seq, pass, left, approach_only, sweep)
  local cfg, plate = seq.config, seq.plate
  local radius = plate.radius - cfg.regroup_clearance - (pass - 1) * cfg.regroup_pass_step
  if radius < MIN_REGROUP_RADIUS then return nil, string.format("regroup radius %.3f m is too small", radius) end
  local centre = { plate.centre[1], plate.centre[2], plate.floor_z + cfg.regroup_height }
  -- The arc lasts pi R / v (eq. 10) and turns the pusher by pi: on a small radius, slower than
  -- regroup_speed where the turning rate and acceleration limits need it (motions use the share
  -- motion_limit_share of the limits; a trapezoid covering X at rate r and acceleration a takes
  -- X / r + r / a).
  local share = cfg.motion_limit_share
  local w, aw = share * cfg.angular_speed, share * cfg.angular_accel
  local v, av = share * cfg.linear_speed, share * cfg.linear_accel
  local t_min = math.max(math.pi / w + w / aw, math.pi * radius / v + v / av)
  local speed = math.min(cfg.regroup_speed, math.pi * radius / (1.01 * t_min))
  return { centre = centre, radius = radius, start_deg = host.bottom_angle(centre, seq.mouth.xyz),
           direction = host.regroup_direction(centre, seq.mouth.xyz, left), speed = speed,
           approach_speed = cfg.move_speed, approach_only = approach_only, blade_angle_deg = cfg.regroup_blade_angle_deg,
           sweep_to = sweep and cfg.regroup_sweep_to or nil, sweep_from = plate.radius - SWEEP_WALL_GAP }
end

-- Gather's second press: the pusher to the bottom of the plate, facing left (Section III.C, 1).
function steps.to_bottom(seq)
  local first, why = arc(seq, 1, true, true)
  if not first then return false, why end
  return follow(seq, arm.regroup(first))
end

-- Gather's third press: the regrouping sequence (Section III.C): the arc along the inner edge
-- on the left, back to the bottom facing right, the arc on the right; with user.regroup_passes
-- > 1, again on smaller radii (Section VII.A); with user.regroup_sweep_to >= 0 the last arc
-- ends with the inward push: both arcs leave their food piled past the far end of the plate,
-- and the pusher, come down behind that pile facing the centre, pushes it in.
function steps.regroup(seq)
  local cfg = seq.config
  local smallest = seq.plate.radius - cfg.regroup_clearance - (cfg.regroup_passes - 1) * cfg.regroup_pass_step
  if smallest < MIN_REGROUP_RADIUS then  -- said before any arc is planned
    return false, string.format("%d regroup passes need an inner radius of at least %.3f m (the plate's is %.3f m): "
                                .. "lower user.regroup_passes or user.regroup_pass_step", cfg.regroup_passes,
                                seq.plate.radius - smallest + MIN_REGROUP_RADIUS, seq.plate.radius)
  end
  -- Every arc is planned from where the one before it ends, before the first moves (arm.regroup).
  local arcs = {}
  for pass = 1, cfg.regroup_passes do
    for _, left in ipairs({ true, false }) do
      local last = pass == cfg.regroup_passes and not left
      arcs[#arcs + 1] = assert(arc(seq, pass, left, false, last and cfg.regroup_sweep_to >= 0))
    end
  end
  local ok, why = follow(seq, arm.regroup(table.unpack(arcs)))
  if not ok then return false, why end
  -- The inward push left the food at the centre: the scoop pattern starts again there.
  if seq.config.regroup_sweep_to >= 0 then seq.cycle_target = 0 end
  return true
end

return steps
