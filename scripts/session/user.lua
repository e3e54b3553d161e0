-- A simulated user's hands, for scenario scripts: jog the arm to a point or an orientation
-- with the jog keys, as a person with the joystick would (Section III.A), then Record.
--   local user = require("session.user")
--   user.point("pusher", {0, 0, -1})           -- pusher straight down
--   user.move_along("spoon", xyz, {0, 1, 0}, {0, 0, 1})  -- spoon tip to xyz, pointing +y, level
--   user.jog_to({0.5, -0.05, 0.75}, "pusher")  -- its tip there
--   user.record()                              -- press Record, return the "recorded" event
-- Every helper holds and releases keys each tick (bang-bang with braking: a key is released
-- when the arm would otherwise overshoot at the scene's acceleration limit) and waits until the
-- arm holds still within the tolerance. Errors after `timeout` seconds (default 60).
local user = {}

local LINEAR = { "x", "y", "z" }
local ANGULAR = { "rx", "ry", "rz" }

local function dot(a, b) return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] end
local function cross(a, b) return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1] } end
local function sub(a, b) return { a[1] - b[1], a[2] - b[2], a[3] - b[3] } end
local function norm(a) return math.sqrt(dot(a, a)) end

-- The jog axes in the world: the active tool's tip frame (x = up x forward, y = up, z = forward)
-- or the world axes, as the scene's user.jog_frame says.
local function jog_axes(r, sc)
  if sc.jog_frame == "world" then return { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } end
  local t = r[r.tool]
  return { cross(t.up, t.forward), t.up, t.forward }
end

-- Sets the jog keys of one group (names "x","y","z" or "rx","ry","rz") to want[i] in {-1, 0, 1}:
-- jog+NAME held for 1, jog-NAME for -1, both up for 0. `down(key)` says whether a key is down
-- (default is_held: as last set, this tick's presses included; is_down would see them only at the
-- next tick, and a second release in the same tick was an error) and `press(key, down)` holds or
-- releases it (default hold / release).
function user.set_keys(names, want, down, press)
  down = down or is_held
  for i, n in ipairs(names) do
    for _, sign in ipairs({ 1, -1 }) do
      local key = (sign > 0 and "jog+" or "jog-") .. n
      local should = want[i] == sign
      if should ~= down(key) then
        if press then press(key, should) elseif should then hold(key) else release(key) end
      end
    end
  end
end
local set_keys = user.set_keys

local function release_all()
  set_keys(LINEAR, { 0, 0, 0 })
  set_keys(ANGULAR, { 0, 0, 0 })
end

-- Bang-bang on an error expressed along the jog axes; v is the velocity along them.
local function decide(err, vel, tol, accel)
  local want = {}
  for i = 1, 3 do
    local e, v = err[i], vel[i]
    local braking = v * v / (2 * accel)
    if math.abs(e) <= tol or (e * v > 0 and math.abs(e) <= braking + 0.25 * tol) then
      want[i] = 0
    else
      want[i] = e > 0 and 1 or -1
    end
  end
  return want
end

-- True when a contact pair names `tool` and a body whose name starts with `body` (a person sees
-- and feels the utensil touch the plate and stops pushing).
local function touching(r, tool, body)
  for _, c in ipairs(r.contacts) do
    if (c.a == tool and c.b:sub(1, #body) == body) or (c.b == tool and c.a:sub(1, #body) == body) then return true end
  end
  return false
end

local give_up_at_singularity = false  -- set by attempt(..., true): see there
local give_up_when_stalled = false  -- within an attempt and its backing out: a jog held still STALL_S errs at once
local STALL_S = 2  -- s: a person whose push does not move the arm for this long tries something else
local trail = nil  -- within an attempt: the poses its moves reached, in order (attempt backs out along them)

-- Servo loop over the jog groups `groups` (each { names, error_of(r) -> world vector, tol, accel_of(sc) }):
-- all groups move at once; done when every error is within its tolerance and the arm is still,
-- or (with `touch` = { tool, body }) as soon as that tool touches that body. With `touch[3]` (a
-- height, m) the tool's tip below it moves by taps, a key held one tick in three, as a person
-- nears a surface they expect to touch.
local function servo(groups, timeout, what, touch)
  local sc = scene()
  local t_end = now() + (timeout or 60)
  local prev, prev_t, ticks = {}, nil, 0
  local still_t, still_at = now(), robot().spoon  -- since when, and where, the tool has not moved
  while true do
    local r = robot()
    local axes = jog_axes(r, sc)
    local done = r.speed < 1e-4
    local errs = {}
    for g, group in ipairs(groups) do
      local e_world = group.error_of(r)
      local err = { dot(e_world, axes[1]), dot(e_world, axes[2]), dot(e_world, axes[3]) }
      local vel = { 0, 0, 0 }
      if prev[g] and r.t > prev_t then
        -- velocity along the axes from the change of the error (the target does not move)
        for i = 1, 3 do vel[i] = (prev[g][i] - err[i]) / (r.t - prev_t) end
      end
      prev[g] = err
      errs[g] = { err = err, vel = vel }
      for i = 1, 3 do done = done and math.abs(err[i]) <= group.tol and math.abs(vel[i]) < 1e-3 end
    end
    prev_t = r.t
    if touch and touching(r, touch[1], touch[2]) then
      release_all()
      return "touched"
    end
    if done then
      release_all()
      return
    end
    if give_up_at_singularity and r.scale < 0.5 and r.limit:find("near a singularity", 1, true) then
      release_all()
      error(string.format("%s: the arm slows at a singularity (%s)", what, r.limit), 3)
    end
    if norm(sub(r.spoon.xyz, still_at.xyz)) > 0.002 or norm(sub(r.spoon.forward, still_at.forward)) > 0.02 then
      still_t, still_at = now(), r.spoon
    elseif give_up_when_stalled and r.limit ~= "" and now() - still_t >= STALL_S then
      release_all()
      error(string.format("%s: stalled for %g s (the arm held back: %s)", what, STALL_S, r.limit), 3)
    end
    if now() >= t_end then
      release_all()
      local e = errs[1].err
      local held = r.limit ~= "" and "; the arm held back: " .. r.limit or ""
      error(string.format("%s: not there after %g s (error %.4f, %.4f, %.4f)%s", what, timeout or 60, e[1], e[2], e[3], held), 3)
    end
    local tapping = touch and touch[3] and r[touch[1]].xyz[3] < touch[3]
    ticks = ticks + 1
    for g, group in ipairs(groups) do
      local want = decide(errs[g].err, errs[g].vel, group.tol, group.accel_of(sc))
      if tapping and ticks % 3 ~= 0 then
        want = { 0, 0, 0 }
      elseif tapping and group.names == LINEAR and (want[1] ~= 0 or want[2] ~= 0 or want[3] ~= 0) then
        -- a gentle tap: the keys' first tick reaches the acceleration limit along their sum, so
        -- the idle axes held too, to alternate sides, slow the tap along the one that moves (a
        -- tap at that tick's full 6 mm/s strikes the floor at up to 25 N)
        local side = (ticks // 3) % 2 == 0 and 1 or -1
        for i = 1, 3 do if want[i] == 0 then want[i] = side end end
      end
      set_keys(group.names, want)
    end
    wait(0.01)
  end
end

local function position_group(xyz, tool, tol)
  return { names = LINEAR, tol = tol or 0.0003, accel_of = function(sc) return sc.linear_accel end,
           error_of = function(r) return sub(xyz, r[tool].xyz) end }
end

-- Rotations as 3x3 tables of columns {x, y, z} (the tool frame's axes in the world).
local function frame(forward, up)
  local x = cross(up, forward)
  local n = norm(x)
  x = { x[1] / n, x[2] / n, x[3] / n }
  return { x, cross(forward, x), forward }
end

-- Rotation vector (world) of the turn from frame a to frame b: log(b a^T).
local function rotation_vector(a, b)
  local m = {}  -- m = b a^T, m[i][j] = sum_k b[k][i] a[k][j]
  for i = 1, 3 do
    m[i] = {}
    for j = 1, 3 do m[i][j] = b[1][i] * a[1][j] + b[2][i] * a[2][j] + b[3][i] * a[3][j] end
  end
  local c = math.max(-1, math.min(1, (m[1][1] + m[2][2] + m[3][3] - 1) / 2))
  local angle = math.acos(c)
  local v = { m[3][2] - m[2][3], m[1][3] - m[3][1], m[2][1] - m[1][2] }
  local s = norm(v)
  if s < 1e-12 then return { 0, 0, 0 } end
  return { v[1] / s * angle, v[2] / s * angle, v[3] / s * angle }
end

-- Turns frame a by the rotation vector w (Rodrigues on each axis).
local function turned(a, w)
  local angle = norm(w)
  if angle < 1e-12 then return a end
  local k = { w[1] / angle, w[2] / angle, w[3] / angle }
  local c, sn = math.cos(angle), math.sin(angle)
  local out = {}
  for i = 1, 3 do
    local v = a[i]
    local kv = cross(k, v)
    local kd = dot(k, v) * (1 - c)
    out[i] = { v[1] * c + kv[1] * sn + k[1] * kd, v[2] * c + kv[2] * sn + k[2] * kd, v[3] * c + kv[3] * sn + k[3] * kd }
  end
  return out
end

-- The target frame for `tool`: forward along `dir`; its up along `up`, or (nil) as close to the
-- tool's current up as the new forward allows.
local function target_frame(r, tool, dir, up)
  if not up then
    local u = r[tool].up
    local d = dot(u, dir)
    up = { u[1] - d * dir[1], u[2] - d * dir[2], u[3] - d * dir[3] }
    if norm(up) < 1e-6 then up = cross(dir, cross(r[tool].up, r[tool].forward)) end
  end
  return frame(dir, up)
end

local function orientation_group(tool, target, tol)
  return { names = ANGULAR, tol = tol or 0.01, accel_of = function(sc) return sc.angular_accel end,
           error_of = function(r) return rotation_vector(frame(r[tool].forward, r[tool].up), target) end }
end

-- Jogs `tool`'s tip ("spoon" or "pusher") to world point `xyz` (m) within `tol` (default 0.3 mm);
-- with `until_touching` (a body name prefix, "plate") it stops short where the tool touches that
-- body, as a person does, and returns "touched"; with `taps_below` (m) too, the tip below that
-- height moves by taps (servo above).
function user.jog_to(xyz, tool, tol, timeout, until_touching, taps_below)
  tool = tool or "spoon"
  local touched = servo({ position_group(xyz, tool, tol) }, timeout, "jog_to",
                        until_touching and { tool, until_touching, taps_below })
  return touched  -- not a tail call: an error names the caller's line
end

-- Turns the arm until `tool`'s forward axis points along the world direction `dir` (unit) and
-- its up axis along `up` (or as close to its current up as possible), within `tol` rad (default 0.01).
function user.point(tool, dir, up, tol, timeout)
  servo({ orientation_group(tool, target_frame(robot(), tool, dir, up), tol) }, timeout, "point")
end

-- Both at once, along the straight line and the steady turn from where the tool is (through
-- `steps` intermediate poses, default 10), as a careful person does to stay clear of the arm's
-- singularities: `tool`'s tip to `xyz`, its forward axis along `dir`, its up along `up` (optional).
function user.move_along(tool, xyz, dir, up, tol, timeout, steps)
  steps = steps or 10
  local r = robot()
  local p0 = r[tool].xyz
  local f0 = frame(r[tool].forward, r[tool].up)
  local f1 = target_frame(r, tool, dir, up)
  local w = rotation_vector(f0, f1)
  for k = 1, steps do
    local u = k / steps
    local p = { p0[1] + (xyz[1] - p0[1]) * u, p0[2] + (xyz[2] - p0[2]) * u, p0[3] + (xyz[3] - p0[3]) * u }
    local last = k == steps
    local turn = turned(f0, { w[1] * u, w[2] * u, w[3] * u })
    servo({ position_group(p, tool, last and tol or 0.003), orientation_group(tool, turn, last and 0.01 or 0.03) },
          timeout, "move_along")
    if trail then trail[#trail + 1] = { tool = tool, xyz = p, forward = turn[3], up = turn[2] } end
  end
end

-- Levels the spoon: its forward axis horizontal, keeping its heading.
function user.level_spoon(tol, timeout)
  local f = robot().spoon.forward
  local h = math.sqrt(f[1] * f[1] + f[2] * f[2])
  user.point("spoon", { f[1] / h, f[2] / h, 0 }, { 0, 0, 1 }, tol, timeout)
end

-- Presses Record and returns the event it caused ("recorded", "fitted" or "refused").
function user.record()
  local first = #events() + 1
  press("record")
  local out = {}
  for _, e in ipairs(events(first)) do out[#out + 1] = e end
  return out[1], out
end

-- The initialization step (paper Section III.A) as a person does it with the joystick, using
-- what they see of the scene (scene()): each helper jogs the arm there, presses Record and
-- returns the events the press caused.

-- The mouth: the spoon level, pointing to the user's left across the lips (turned `turn_deg`
-- about the vertical, default 0), its tip `ahead` (default 5 cm) in front of the mouth (along
-- the face's direction, the mouth frame's x).
function user.record_mouth(ahead, turn_deg)
  local mouth = scene().mouth
  local m, f = mouth.xyz, cross(mouth.up, mouth.forward)  -- the mouth frame's x: out of the mouth
  local a = ahead or 0.05
  local front = { m[1] + a * f[1], m[2] + a * f[2], m[3] + a * f[3] }
  local left = cross({ 0, 0, 1 }, f)
  local t = math.rad(turn_deg or 0)
  local dir = { left[1] * math.cos(t) - left[2] * math.sin(t), left[1] * math.sin(t) + left[2] * math.cos(t), 0 }
  user.move_along("spoon", { front[1] + 0.07 * f[1], front[2] + 0.07 * f[2], front[3] + 0.07 * f[3] }, dir, { 0, 0, 1 }, 0.002)
  user.jog_to(front, "spoon", 0.0005)
  return select(2, user.record())
end

-- The plate centre: the pusher pointing straight down, its tip 3 mm above the centre of the floor
-- (off it by the scene's user.record_error, a user who misjudges where the centre is); aiming
-- at or below the floor, the user taps the last centimetre down and stops where the pusher
-- touches the plate.
function user.record_plate_centre()
  local sc = scene()
  local c, e = sc.plate_centre, sc.record_error
  local aim = sc.floor_z + 0.003 + e[3]
  local taps = aim < sc.floor_z + 0.002 and sc.floor_z + 0.01 or nil
  user.move_along("pusher", { c[1] + e[1], c[2] + e[2], sc.floor_z + 0.03 + e[3] }, { 0, 0, -1 }, nil, 0.002)

  -- at rest above where the taps begin: jogged there at speed, the tip would reach the floor still fast
  if taps then user.jog_to({ c[1] + e[1], c[2] + e[2], taps + 0.002 }, "pusher", 0.001) end
  user.jog_to({ c[1] + e[1], c[2] + e[2], aim }, "pusher", 0.0005, nil, "plate", taps)
  local out = select(2, user.record())
  user.jog_to({ c[1], c[2], sc.floor_z + 0.15 }, "pusher", 0.002)
  return out
end

-- Points on the inner edge: for each { angle_deg, heading_deg }, the spoon level, pointing along
-- heading_deg, its tip right above the inner edge (where the wall meets the floor) at
-- `angle_deg` about the plate centre, `height` (default 2.5 cm) above the floor -- above the
-- wall's foot rather than against it, since the bowl's rim reaches further than its tip.
-- Returns every event the presses caused.
function user.record_edges(points, height)
  local sc = scene()
  local c, R, fz = sc.plate_centre, sc.plate_radius, sc.floor_z
  local h = height or 0.025
  local out = {}
  for _, ah in ipairs(points) do
    local a, hd = math.rad(ah[1]), math.rad(ah[2])
    local dir, head = { math.cos(a), math.sin(a), 0 }, { math.cos(hd), math.sin(hd), 0 }
    local above = { c[1] + (R - 0.02) * dir[1], c[2] + (R - 0.02) * dir[2], fz + h + 0.035 }
    user.move_along("spoon", above, head, { 0, 0, 1 }, 0.002)
    local edge = { c[1] + R * dir[1], c[2] + R * dir[2], fz + h }
    if not pcall(user.jog_to, edge, "spoon", 0.0003) then
      -- Held on the way down (the bowl, reaching further than its tip, on the rim or the wall):
      -- back up, out over the edge at that height, then straight down.
      wait(0.05)  -- the keys released on the error reach the arm
      user.jog_to(above, "spoon", 0.002)
      user.jog_to({ edge[1], edge[2], above[3] }, "spoon", 0.001)
      user.jog_to(edge, "spoon", 0.0003)
    end
    for _, e in ipairs(select(2, user.record())) do out[#out + 1] = e end
    user.jog_to(above, "spoon", 0.002)
  end
  return out
end

-- The spoon's turns at the mouth (deg about the vertical, user.record_mouth) the user tries in
-- turn: level across the lips, else twisted a little, when the arm slows at the 60 deg wrist's
-- singularity on the way (joint 5 through pi, as with the head moved or turned).
user.MOUTH_TURNS = { 0, -15, 15 }

-- A candidate edge point this close (deg about the plate centre) to one already recorded is
-- passed over: a point recorded twice says nothing new, and the fit refuses nearly collinear points.
user.EDGE_SPACING_DEG = 25

-- Edge points the default scene's arm reaches without a singularity (docs/feeding-mode.md):
-- 130 degrees of the edge, each seen with a heading the wrist allows.
user.DEFAULT_EDGES = { { -40, -10 }, { 20, 20 }, { 90, 60 } }

-- Frees an arm held at a singularity or a joint limit, as a person does who finds the joystick
-- pushing in vain: each jog key alone, those leading towards `pose` (tool, xyz, forward, up) first,
-- held until the arm moves; the one that moves it is held a little longer (half of each key's
-- directions leads out, the limit's or the singular value's change being linear in the command).
-- True when one did.
local function wiggle_free(pose)
  local r, sc = robot(), scene()
  local axes = jog_axes(r, sc)
  local t = r[pose.tool]
  local ep = sub(pose.xyz, t.xyz)
  local ew = rotation_vector(frame(t.forward, t.up), frame(pose.forward, pose.up))
  local keys = {}
  for i = 1, 3 do
    for _, sign in ipairs({ 1, -1 }) do
      keys[#keys + 1] = { "jog" .. (sign > 0 and "+" or "-") .. LINEAR[i], sign * dot(ep, axes[i]) / 0.01 }
      keys[#keys + 1] = { "jog" .. (sign > 0 and "+" or "-") .. ANGULAR[i], sign * dot(ew, axes[i]) / 0.1 }
    end
  end
  table.sort(keys, function(a, b) return a[2] > b[2] end)
  release_all()
  for _, k in ipairs(keys) do
    local r0 = robot()
    local moved = function(far, turn)
      local q = robot()[pose.tool]
      return norm(sub(q.xyz, r0[pose.tool].xyz)) > far or norm(sub(q.forward, r0[pose.tool].forward)) > turn
    end
    hold(k[1])
    local t_end, freed = now() + 0.5, false
    while now() < t_end and not freed do
      wait(0.01)
      freed = moved(0.003, 0.03)
    end
    t_end = now() + 1
    while freed and now() < t_end and not moved(0.015, 0.1) do wait(0.01) end
    release(k[1])
    local t_still = now() + 1
    while robot().speed > 1e-4 and now() < t_still do wait(0.01) end
    if freed then return true end
  end
  return false
end

-- Jogs back to `pose` (a trail's, attempt below) within `near` (m), the arm freed by wiggle_free
-- when it is held on the way: true, or false and why.
local function back_to(pose, near)
  local why
  for _ = 1, 3 do
    local ok
    ok, why = pcall(user.move_along, pose.tool, pose.xyz, pose.forward, pose.up, 0.003, 20, 2)
    if ok or norm(sub(robot()[pose.tool].xyz, pose.xyz)) <= near then return true end
    if not wiggle_free(pose) then break end
  end
  return false, why
end

-- Runs f(...) as an attempt: when a jog stalls (an error: a pose the arm cannot take on that
-- way), the user jogs back to where the tool was before and tries something else, as a person
-- does. With `careful`, the user gives up as soon as the arm slows to under half its speed at a
-- singularity, before it stalls there (backing out from the stall itself may not get free).
-- A jog held still for STALL_S is given up too. Returns true and f's result, or false and why.
local BACK_NEAR = 0.01  -- m
local function attempt(tool, careful, f, ...)
  local r = robot()
  local back = { tool = tool, xyz = r[tool].xyz, forward = r[tool].forward, up = r[tool].up }
  give_up_at_singularity, give_up_when_stalled, trail = careful, true, {}
  local ok, result = pcall(f, ...)
  local reached = trail
  give_up_at_singularity, trail = false, nil
  if ok then
    give_up_when_stalled = false
    return true, result
  end
  wait(0.05)  -- the keys released on the error reach the arm
  -- Back the way the arm came: through the poses its moves reached, the last first, then where
  -- it started (a straight way back from a stall may lead into the same singularity).
  -- A pose on the way back needs only to be neared (within BACK_NEAR), as a person retracing
  -- their moves would, where the arm started too; held on the way, the arm is wiggled free.
  table.insert(reached, 1, back)
  for i = #reached, 1, -1 do
    local ok_back, why_back = back_to(reached[i], BACK_NEAR)
    if not ok_back and (i == 1 or norm(sub(robot()[reached[i].tool].xyz, reached[i].xyz)) > BACK_NEAR) then
      give_up_when_stalled = false
      error(tostring(result) .. "; then backing out: " .. tostring(why_back), 0)
    end
  end
  give_up_when_stalled = false
  return false, result
end

-- The default edge points turned with the direction from the arm's base to the plate: the same
-- points as seen from the arm, for a plate elsewhere (the default scene's direction is 61 deg).
local function turned_edges(sc)
  local c, b = sc.plate_centre, sc.arm_base
  local turn = math.deg(math.atan(c[2] - b[2], c[1] - b[1])) - 61
  local out = {}
  for _, ah in ipairs(user.DEFAULT_EDGES) do out[#out + 1] = { ah[1] + turn, ah[2] + turn } end
  for _, ah in ipairs({ { -10, 5 }, { 55, 40 } }) do out[#out + 1] = { ah[1] + turn, ah[2] + turn } end
  -- then round the rest of the edge, the heading turned with the angle as the default points' are
  -- (about 0.6 deg a deg): where the arm cannot reach the far side, the near one
  for _, a in ipairs({ -80, 130, -110, 160, -140, 180 }) do out[#out + 1] = { a + turn, 0.6 * a + 10 + turn } end
  return out
end

-- The whole initialization: the plate centre, the default edge points, the mouth. Returns every
-- event the Record presses caused. Where a pose cannot be reached on the way the user takes, the
-- user backs out and goes on: without the centre press (the floor then comes from the edge
-- points, user.edge_height), with edge points turned towards the arm until three are recorded,
-- and to the mouth by way of 12 cm higher, or of the point halfway to it at its height.
function user.initialize()
  local out = {}
  local function add(events)
    for _, e in ipairs(events or {}) do out[#out + 1] = e end
  end
  local sc = scene()
  local why = {}
  local h = robot().spoon
  local home = { xyz = h.xyz, forward = h.forward, up = h.up }  -- the arm's home: a via to the mouth
  local ok, centre = attempt("pusher", true, user.record_plate_centre)
  if ok then add(centre) else why[#why + 1] = "centre: " .. tostring(centre) end
  local edges = 0
  local candidates = {}
  for _, p in ipairs(user.DEFAULT_EDGES) do candidates[#candidates + 1] = p end
  if sc.arm_base then
    for _, p in ipairs(turned_edges(sc)) do candidates[#candidates + 1] = p end
  end
  local recorded_at = {}  -- the angles (deg) of the edge points recorded
  local function near_recorded(angle)
    for _, a in ipairs(recorded_at) do
      if math.abs((angle - a + 180) % 360 - 180) < user.EDGE_SPACING_DEG then return true end
    end
    return false
  end
  for _, p in ipairs(candidates) do
    if edges == 3 then break end
    if not near_recorded(p[1]) then
      local done, events = attempt("spoon", true, user.record_edges, { p })
      if done then
        add(events)
        edges = edges + 1
        recorded_at[#recorded_at + 1] = p[1]
      else
        why[#why + 1] = string.format("edge %.0f/%.0f: %s", p[1], p[2], tostring(events))
      end
    end
  end
  if edges < 3 then error("initialize: only " .. edges .. " edge points reached (" .. table.concat(why, "; ") .. ")", 2) end
  -- the mouth: straight from the last edge point; else first up, clear of the plate; else by way
  -- of the arm's home (where the session started: a pose the arm takes well), of the point 20 cm
  -- in front of the mouth, or of the point halfway to it at its height; at each, every turn
  local c, m = sc.plate_centre, sc.mouth.xyz
  local f = cross(sc.mouth.up, sc.mouth.forward)  -- out of the mouth
  local vias = {
    function() local p = robot().spoon.xyz; user.jog_to({ p[1], p[2], p[3] + 0.12 }, "spoon", 0.003) end,
    function() user.move_along("spoon", home.xyz, home.forward, home.up, 0.003) end,
    function() user.move_along("spoon", { m[1] + 0.2 * f[1], m[2] + 0.2 * f[2], m[3] }, { -f[2], f[1], 0 }, { 0, 0, 1 }, 0.003) end,
    function() user.move_along("spoon", { (c[1] + m[1]) / 2, (c[2] + m[2]) / 2, m[3] }, { 0, 1, 0 }, { 0, 0, 1 }, 0.003) end,
  }
  local done, mouth
  local function mouth_turns(how)
    for _, turn in ipairs(user.MOUTH_TURNS) do
      done, mouth = attempt("spoon", true, user.record_mouth, nil, turn)
      if done then return end
      why[#why + 1] = string.format("mouth turned %g deg%s: %s", turn, how, tostring(mouth))
    end
  end
  mouth_turns("")
  for n, via in ipairs(vias) do
    if done then break end
    local there, why_not = attempt("spoon", false, via)
    if there then mouth_turns(" by via " .. n) else why[#why + 1] = "via " .. n .. ": " .. tostring(why_not) end
  end
  if not done then error("initialize: the mouth not reached (" .. table.concat(why, "; ") .. ")", 2) end
  add(mouth)
  return out
end

-- Distance between two points (m).
function user.distance(a, b) return norm(sub(a, b)) end

-- The geometry the helpers use, for other simulated users (scripts/users/manual.lua):
-- jog_axes(robot(), scene()) the three jog axes in the world; frame(forward, up) a rotation as its
-- columns; rotation_vector(a, b) the world rotation vector from frame a to frame b;
-- target_frame(robot(), tool, dir, up?) as user.point aims; touching(robot(), tool, body_prefix).
user.jog_axes, user.frame, user.rotation_vector, user.target_frame, user.touching =
  jog_axes, frame, rotation_vector, target_frame, touching

return user
