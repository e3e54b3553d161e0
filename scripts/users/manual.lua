-- A simulated manual-control user (issue 17, docs/users.md): eats with the JACO joystick alone,
-- i.e. only the jog keys (jog+x ... jog-rz; never Eat, Gather or Record), as a person does:
-- one mode at a time (translation: x, y, z; wrist: rx, ry, rz), a time cost per mode switch, a
-- reaction time before each movement, and each key released late or early by a drawn delay, so
-- that the spoon overshoots or stops short and the person corrects it. Per bite: over the food,
-- spoon nose-down (wrist), down into the food and a drag forward (translation), the spoon tilted
-- up level in the food (wrist), a lift (translation), the spoon turned to point across the lips
-- (wrist), to the mouth (translation), the food taken off the spoon there, and back. The user
-- knows the scene as a person sees it (scene(): the plate, the mouth; where the food lies, from
-- food_particles()), with a drawn aiming error per target. Timing from manual.PARAMS, drawn
-- with the run's seed. It stops `duration_s` (600) after its first key press.
--   require("users.manual").run({ duration_s = 600 })
-- opts: duration_s, volume_ml (default 350; `--set food.volume_ml=...` overrides it), params
-- (fields of manual.PARAMS to replace). Returns { bites (arrivals at the mouth), delivered, ... }.
local timing = require("users.timing")
local user = require("session.user")

local manual = {}

manual.PARAMS = {
  reaction = timing.HUMAN.reaction,
  take_off = timing.HUMAN.take_off,
  oral = timing.HUMAN.oral,
  -- switching the joystick between translation and wrist mode (a button press and the
  -- re-orientation of the person's plan)
  mode_switch = { dist = "lognormal", median = 1.0, gsd = 1.4, min = 0.4, max = 4 },
  -- when a key is released relative to the moment that would stop the arm on target: > 0 late
  -- (overshoot), < 0 early (short), s
  release_delay = { dist = "normal", mean = 0.05, sd = 0.05, min = -0.10, max = 0.30 },
  -- the aiming error per target and axis: where the person thinks the target is (m, rad)
  aim_m = { dist = "normal", mean = 0, sd = 0.003, min = -0.01, max = 0.01 },
  aim_rad = { dist = "normal", mean = 0, sd = 0.03, min = -0.1, max = 0.1 },
  -- how close is close enough for the person (per jog axis)
  tol_m = 0.005,
  tol_rad = 0.05,
  -- the scoop by hand: nose-down pitch, heading (deg, as the feeding mode's default scoop from
  -- the home pose), drag length (m), the height over the floor the tip is brought down to (m)
  scoop_pitch_deg = 31,
  scoop_heading_deg = 21,
  drag_m = 0.025,
  scoop_depth_m = 0.001,
  -- the spoon's tip in front of the mouth (m, as the Record initialization's mouth point)
  mouth_ahead_m = 0.05,
  -- at most this many corrective movements per target
  max_moves = 10,
}

local LINEAR = { "x", "y", "z" }
local ANGULAR = { "rx", "ry", "rz" }

local function dot(a, b) return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] end
local function add(a, b, s) s = s or 1 return { a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3] } end

local TimeUp = {}  -- raised (as an error value) when the session's time is over

function manual.run(opts)
  opts = opts or {}
  local p = timing.params(manual.PARAMS, opts.params)
  set_scene("food.volume_ml", opts.volume_ml or 350)
  local duration = opts.duration_s or 600
  local sc = scene()
  local tally = timing.tally()
  local mode = nil
  local t_first, t_end = nil, math.huge
  local keys_used = {}
  local pressed = {}  -- the keys this user holds down (is_down only sees a key at the next tick)

  local function check_time()
    if now() >= t_end then error(TimeUp, 0) end
  end

  local function key(name, down)
    if not t_first then
      t_first = now()
      t_end = t_first + duration
      log(string.format("user: first key press; the session ends at %.1f s", t_end))
    end
    keys_used[name] = true
    pressed[name] = down or nil
    if down then hold(name) else release(name) end
  end

  local function set_keys(names, want)
    user.set_keys(names, want, function(k) return pressed[k] == true end, key)
  end
  local function release_all()
    set_keys(LINEAR, { 0, 0, 0 })
    set_keys(ANGULAR, { 0, 0, 0 })
  end

  local function switch(to)
    if mode == to then return end
    if mode ~= nil then timing.wait(p.mode_switch, "mode_switch", tally) end
    mode = to
    check_time()
  end

  -- The error along the jog axes of `error_of(r)` (a world vector).
  local function along(r, e)
    local ax = user.jog_axes(r, sc)
    return { dot(e, ax[1]), dot(e, ax[2]), dot(e, ax[3]) }
  end

  -- One movement: the keys towards the target pressed at once (the stick pushed that way), each
  -- released when the person judges the arm will stop on target, shifted by a drawn delay.
  -- Returns "moved", "touched" (touch = body prefix the spoon touched) or "stalled".
  local function submove(names, error_of, tol, accel, touch)
    local r = robot()
    local err = along(r, error_of(r))
    local want, delay = {}, {}
    for i = 1, 3 do
      want[i] = math.abs(err[i]) > tol and (err[i] > 0 and 1 or -1) or 0
      if want[i] ~= 0 then delay[i] = timing.draw(p.release_delay) end
    end
    set_keys(names, want)
    local prev, prev_t, t0 = err, r.t, now()
    local mark, mark_t = err, now()
    local moving_seen
    while want[1] ~= 0 or want[2] ~= 0 or want[3] ~= 0 do
      if now() >= t_end then
        release_all()
        error(TimeUp, 0)
      end
      wait(0.01)
      r = robot()
      err = along(r, error_of(r))
      local dt = r.t - prev_t
      for i = 1, 3 do
        if want[i] ~= 0 and dt > 0 then
          local v = math.max(0, want[i] * (prev[i] - err[i]) / dt)
          local remaining = want[i] * err[i]
          if remaining <= v * v / (2 * accel) - v * delay[i] then want[i] = 0 end
        end
      end
      prev, prev_t = err, r.t
      -- moving: the error changed by more than a tenth of the tolerance on some axis in the
      -- last second (a person sees the arm stop short)
      if now() - mark_t >= 1.0 then
        moving_seen = false
        for i = 1, 3 do
          if math.abs(err[i] - mark[i]) > 0.1 * tol then moving_seen = true end
        end
        if not moving_seen then
          if opts.verbose then
            log(string.format("user:   stalled: scale %s limit %s q %s", tostring(r.scale), tostring(r.limit), table.concat(r.q, ",")))
          end
          release_all()
          return "stalled"
        end
        mark, mark_t = err, now()
      end
      if touch and user.touching(r, "spoon", touch) then
        release_all()
        wait(0.1)
        return "touched"
      end
      if now() - t0 > 30 then
        release_all()
        return "stalled"
      end
      set_keys(names, want)
    end
    -- the arm brakes; the person watches it come to rest (no joint turning faster than 0.002 rad/s)
    local t_rest = now() + 2
    local q0 = robot().q
    while now() < t_rest do
      wait(0.01)
      local q = robot().q
      local fastest = 0
      for j = 1, #q do fastest = math.max(fastest, math.abs(q[j] - q0[j]) / 0.01) end
      q0 = q
      if fastest < 0.002 then break end
    end
    return "moved"
  end

  -- Caught (four movements in a row stalled, each backed out of): the person tries each key in
  -- turn, briefly, until one moves the arm.
  local stuck = 0
  local function escape()
    log("user: the arm is caught; trying each key")
    for _, group in ipairs({ { "translation", LINEAR }, { "wrist", ANGULAR } }) do
      switch(group[1])
      for _, n in ipairs(group[2]) do
        for _, sign in ipairs({ "+", "-" }) do
          local k = "jog" .. sign .. n
          local q0 = robot().q
          timing.wait(p.reaction, "reaction", tally)
          key(k, true)
          wait(0.5)
          key(k, false)
          wait(0.3)
          local q, moved = robot().q, 0
          for j = 1, #q do moved = math.max(moved, math.abs(q[j] - q0[j])) end
          if moved > 0.01 then
            log("user: " .. k .. " moves it")
            stuck = 0
            return
          end
        end
      end
    end
  end

  -- Moves until the target is within tolerance on every axis: a reaction time, a movement, and
  -- corrections. Returns true, "touched", or false (not there after p.max_moves, or stalled).
  local function move(kind, error_of, what, touch)
    local names = kind == "translation" and LINEAR or ANGULAR
    local tol = kind == "translation" and p.tol_m or p.tol_rad
    local accel = kind == "translation" and sc.linear_accel or sc.angular_accel
    local t_move = now()
    for n = 1, p.max_moves do
      local err = along(robot(), error_of(robot()))
      if math.abs(err[1]) <= tol and math.abs(err[2]) <= tol and math.abs(err[3]) <= tol then
        if opts.verbose then log(string.format("user: %s in %.1f s, %d movements", what, now() - t_move, n - 1)) end
        return true
      end
      switch(kind)  -- only when the person has to move in that mode
      timing.wait(p.reaction, "reaction", tally)
      check_time()
      local t = now()
      local r0 = robot()
      local back_xyz, back_frame = r0.spoon.xyz, user.frame(r0.spoon.forward, r0.spoon.up)
      local res = submove(names, error_of, tol, accel, touch)
      if opts.verbose then
        local e = along(robot(), error_of(robot()))
        log(string.format("user:   %s movement %d: %s in %.1f s, error %.4f %.4f %.4f", what, n, res, now() - t, e[1], e[2], e[3]))
      end
      tally.add(kind, now() - t)
      if n > 1 then tally.add("correction", 0) end
      if res == "touched" then return "touched" end
      if res == "stalled" then
        -- the arm is caught (a singularity, a joint limit): back the way it came, which leads out
        stuck = stuck + 1
        log("user: " .. what .. ": the arm does not move that way; backing out")
        local back = kind == "translation" and function(rr) return add(back_xyz, rr.spoon.xyz, -1) end or
                     function(rr) return user.rotation_vector(user.frame(rr.spoon.forward, rr.spoon.up), back_frame) end
        timing.wait(p.reaction, "reaction", tally)
        local t_back = now()
        submove(names, back, tol, accel)
        tally.add(kind, now() - t_back)
        if stuck >= 4 then escape() end
        return false
      end
      stuck = 0
    end
    log("user: " .. what .. ": not there after " .. p.max_moves .. " movements; going on")
    return false
  end

  local function aim_point(xyz)
    return { xyz[1] + timing.draw(p.aim_m), xyz[2] + timing.draw(p.aim_m), xyz[3] + timing.draw(p.aim_m) }
  end
  local function to_point(xyz, what, touch)
    local target = aim_point(xyz)
    return move("translation", function(r) return add(target, r.spoon.xyz, -1) end, what, touch)
  end
  -- the spoon's forward along `dir`, its up along `up` (or as near its current up as possible)
  local function to_orientation(dir, up, what)
    local a = { timing.draw(p.aim_rad), timing.draw(p.aim_rad), timing.draw(p.aim_rad) }
    local r = robot()
    local target = user.target_frame(r, "spoon", dir, up)
    -- turned by the aiming error
    local function turned(f, w)
      local angle = math.sqrt(dot(w, w))
      if angle < 1e-12 then return f end
      local k = { w[1] / angle, w[2] / angle, w[3] / angle }
      local c, s = math.cos(angle), math.sin(angle)
      local out = {}
      for i = 1, 3 do
        local v = f[i]
        local kv = { k[2] * v[3] - k[3] * v[2], k[3] * v[1] - k[1] * v[3], k[1] * v[2] - k[2] * v[1] }
        local kd = dot(k, v) * (1 - c)
        out[i] = { v[1] * c + kv[1] * s + k[1] * kd, v[2] * c + kv[2] * s + k[2] * kd, v[3] * c + kv[3] * s + k[3] * kd }
      end
      return out
    end
    target = turned(target, a)
    return move("wrist", function(rr) return user.rotation_vector(user.frame(rr.spoon.forward, rr.spoon.up), target) end, what)
  end

  -- Where to scoop: of the centre and six points 3 cm around it, the one with the most food on
  -- the plate within 2 cm (what a person sees), kept 2.5 cm inside the wall.
  local c, R, fz = sc.plate_centre, sc.plate_radius, sc.floor_z
  local function scoop_spot(rank)
    local parts = food_particles() or {}
    local spots = {}
    for k = 0, 6 do
      local sp = k == 0 and { c[1], c[2] } or
                 { c[1] + 0.03 * math.cos(k * math.pi / 3), c[2] + 0.03 * math.sin(k * math.pi / 3) }
      local n = 0
      for _, q in ipairs(parts) do
        if q.fate == "on_plate" and (q.x - sp[1]) ^ 2 + (q.y - sp[2]) ^ 2 < 0.02 ^ 2 then n = n + 1 end
      end
      spots[#spots + 1] = { sp, n, k }
    end
    table.sort(spots, function(a, b) if a[2] ~= b[2] then return a[2] > b[2] end return a[3] < b[3] end)
    return spots[math.min(rank or 1, #spots)][1]
  end

  local h = math.rad(p.scoop_heading_deg)
  local hd = { math.cos(h), math.sin(h), 0 }
  local pitch = math.rad(p.scoop_pitch_deg)
  local down_dir = { math.cos(pitch) * hd[1], math.cos(pitch) * hd[2], -math.sin(pitch) }
  local mouth = sc.mouth
  local out = { mouth.up[2] * mouth.forward[3] - mouth.up[3] * mouth.forward[2],
                mouth.up[3] * mouth.forward[1] - mouth.up[1] * mouth.forward[3],
                mouth.up[1] * mouth.forward[2] - mouth.up[2] * mouth.forward[1] }  -- out of the mouth
  local left = { -out[2], out[1], 0 }  -- across the lips, to the user's left
  local front = add(mouth.xyz, out, p.mouth_ahead_m)
  local approach = add(front, out, 0.07)

  local bites, swallowed_at, last_delivered, scoops_again = 0, -math.huge, 0, 0
  -- Where the wrist turns the spoon freely between the scoop's orientation and the mouth's:
  -- halfway from the plate to the mouth, halfway up (over the plate and in front of the face
  -- the JACO's wrist meets its singularity, joint 5 at 180 degrees, before the turn is done).
  local via = { (c[1] + mouth.xyz[1]) / 2, (c[2] + mouth.xyz[2]) / 2, (fz + mouth.xyz[3]) / 2 }

  local function one_bite()
    -- the scoop, again from the next best spot when the spoon came up empty (a person sees it)
    local finish, on
    for try = 1, 3 do
      local spot = scoop_spot(try)
      -- the spoon pushed forward along itself (nose-down, the one jog key a joystick user
      -- pushes in the tool frame) from just over the food down into it, ending at the floor
      finish = { spot[1] + 0.4 * p.drag_m * hd[1], spot[2] + 0.4 * p.drag_m * hd[2], fz + p.scoop_depth_m }
      local start = add(finish, down_dir, -p.drag_m)
      -- the spoon nose-down for the scoop, then over the food and down to just over it
      to_orientation(down_dir, nil, "spoon nose-down")
      to_point({ start[1], start[2], start[3] + 0.04 }, "over the food")
      to_point(start, "down to the food")
      -- forward into the food, stopping where the spoon touches the plate
      to_point(finish, "into the food", "plate")
      -- level in the food
      to_orientation(hd, { 0, 0, 1 }, "spoon level")
      local f = food()
      on = f and f.on_spoon or 0
      if on > 0 or try == 3 or not f then break end
      scoops_again = scoops_again + 1
      log("user: the spoon came up empty; scooping again")
      to_point({ finish[1], finish[2], fz + 0.05 }, "up to scoop again")
    end
    -- straight up first: the diagonal from the plate to the via point folds the elbow onto
    -- joint 3's limit for some scoop spots
    to_point({ finish[1], finish[2], via[3] }, "lift")
    to_point(via, "away from the plate")
    -- the spoon across the lips, in front of the mouth, then to the mouth once the last bite is swallowed
    if to_orientation(left, { 0, 0, 1 }, "spoon across the lips") ~= true then
      log("user: cannot turn the spoon to the mouth; back to the plate")
      return
    end
    to_point(approach, "towards the mouth")
    if now() < swallowed_at then
      tally.add("chewing", swallowed_at - now())
      wait(swallowed_at - now())
    end
    to_point(front, "at the mouth")
    timing.wait(p.take_off, "take_off", tally)
    swallowed_at = now() + timing.draw(p.oral)
    bites = bites + 1
    local f = food() or { delivered = 0, spilled = 0 }
    log(string.format("at the mouth %d: %d particles delivered (%d scooped; %d in all, %d spilled) at %.1f s",
                      bites, f.delivered - last_delivered, on, f.delivered, f.spilled, now()))
    last_delivered = f.delivered
    -- back from the mouth straight to where the wrist turns (by way of the approach point the
    -- arm meets the wrist's singularity); failing that, down first
    if to_point(via, "back towards the plate") ~= true then
      local r = robot()
      to_point({ r.spoon.xyz[1], r.spoon.xyz[2], via[3] }, "down, away from the mouth")
      to_point(via, "back towards the plate")
    end
  end

  local ok, why = pcall(function()
    while true do one_bite() end
  end)
  release_all()
  if not ok and why ~= TimeUp then error(why, 0) end
  local f = food() or { delivered = 0, spilled = 0 }
  local used = {}
  for k in pairs(keys_used) do used[#used + 1] = k end
  table.sort(used)
  local total = t_first and (now() - t_first) or 0
  log(string.format("manual session over: %d particles delivered, %d times at the mouth in %.0f s (%.2f a minute; %d scoops again); %d spilled",
                    f.delivered, bites, total, total > 0 and bites * 60 / total or 0, scoops_again, f.spilled))
  log("user's time: " .. tally.summary())
  log("keys used: " .. table.concat(used, " "))
  return { bites = bites, delivered = f.delivered, keys = used, t_first = t_first, seconds = tally.seconds,
           counts = tally.counts, duration_s = total }
end

return manual
