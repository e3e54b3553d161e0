-- The scenario API (docs/lua-api.md, "Scenario scripts"): the globals a scenario script — a
-- simulated user — calls, built on the engine's sim_* bindings (engine/src/session/scenario_bindings.cpp).
-- The engine runs the scenario's main chunk as a coroutine and resumes it once per control tick
-- (10 ms of simulated time), before the sequencer and the arm; every wait yields until its
-- condition holds. The simulation starts at the first call that needs it (a key, a wait, a
-- read of the robot); use_scene and set_scene must come before that.
local api = {}

local started = false
local function ensure()
  if not started then
    started = true
    math.randomseed(sim_start())  -- the scenario's math.random follows the run's seed too
  end
end

local function global(name, fn) rawset(_G, name, fn) end

local function default(v, d)
  if v == nil then return d end
  return v
end

global("use_scene", function(path) sim_use_scene(path) end)
global("set_scene", function(field, value) sim_set_scene(field, value) end)

global("now", function() ensure() return sim_now() end)
global("robot", function() ensure() return sim_robot() end)
-- the food now: nil without food, else { initial, on_plate, on_spoon, delivered, spilled, on_face,
-- central (share of the food on the plate within its central third), bites, successful, awake }
global("food", function() ensure() return sim_food() end)
-- every particle: { {x, y, z, fate}, ... } (world, m; fate "on_plate", "on_spoon", ...), nil without food
global("food_particles", function() ensure() return sim_food_particles() end)
global("state", function() ensure() return sim_state() end)
global("recorded", function() ensure() return sim_recorded() end)
global("scene", function() ensure() return sim_scene() end)
global("is_down", function(key) ensure() return sim_is_down(key) end)
-- is_held(key): down as this scenario last set it, a hold or release of this tick included
global("is_held", function(key) ensure() return sim_is_held(key) end)
global("events", function(first) ensure() return sim_events(first) end)
global("log", function(...) sim_log(...) end)

-- One tick of simulated time.
local function tick()
  ensure()
  coroutine.yield()
end

-- A duration argument of `fn`: a finite number >= 0, else an error at the line that called `fn`.
local function seconds_arg(fn, v)
  if type(v) ~= "number" or v ~= v or v < 0 or v == math.huge then
    error(fn .. ": seconds must be a finite number >= 0 (got " .. tostring(v) .. ")", 3)
  end
  return v
end

-- wait(seconds): lets `seconds` of simulated time pass (rounded up to whole ticks).
global("wait", function(seconds)
  ensure()
  local t_end = sim_now() + seconds_arg("wait", seconds) - 1e-9
  while sim_now() < t_end do tick() end
end)

-- wait_until(predicate, timeout = 60, what = "condition"): ticks until predicate() is true;
-- an error after `timeout` seconds.
local function wait_until(predicate, timeout, what)
  ensure()
  local t_end = sim_now() + default(timeout, 60)
  while not predicate() do
    if sim_now() >= t_end then
      error(string.format("timed out after %g s waiting for %s (state %s)", default(timeout, 60), what or "a condition",
                          sim_state()), 3)
    end
    tick()
  end
end
global("wait_until", function(predicate, timeout, what) wait_until(predicate, timeout, what) end)

-- wait_state(name, timeout = 60): ticks until the sequencer is in state `name`.
global("wait_state", function(name, timeout)
  wait_until(function() return sim_state() == name end, timeout, "state '" .. name .. "'")
end)

-- wait_event(kinds, timeout = 60, detail = nil, since = nil) -> the event: ticks until an event
-- of kind `kinds` (a string, or a list of strings) happens after this call -- or, with `since`,
-- from event number `since` on (#events() + 1 taken before a press catches what the press did);
-- with `detail`, only events whose detail contains that text (plain, not a pattern).
local function wait_event(kinds, timeout, detail, since)
  ensure()
  if type(kinds) == "string" then kinds = { kinds } end
  local seen = since and since - 1 or sim_event_count()
  local found
  local function match()
    for _, e in ipairs(sim_events(seen + 1)) do
      seen = e.index
      for _, k in ipairs(kinds) do
        if e.kind == k and (detail == nil or e.detail:find(detail, 1, true)) then
          found = e
          return true
        end
      end
    end
    return false
  end
  -- events may come in the tick the waiting starts: check before the first yield
  wait_until(match, timeout, "event " .. table.concat(kinds, "|") .. (detail and (" '" .. detail .. "'") or ""))
  return found
end
global("wait_event", wait_event)

-- hold(key), release(key): the key goes down / up now (keys: eat, gather, record, jog+x ... jog-rz).
global("hold", function(key)
  ensure()
  if not sim_key(key, true) then error("hold: '" .. key .. "' is already down", 2) end
end)
global("release", function(key)
  ensure()
  if not sim_key(key, false) then error("release: '" .. key .. "' is not down", 2) end
end)

-- press(key, seconds = 0.1): down, `seconds` of holding, up.
global("press", function(key, seconds)
  seconds = seconds_arg("press", default(seconds, 0.1))
  ensure()
  if not sim_key(key, true) then error("press: '" .. key .. "' is already down", 2) end
  _G.wait(default(seconds, 0.1))
  sim_key(key, false)
end)

-- step(button, timeout = 60) -> the event that ended it: holds `button` until the step it
-- starts ends ("end"), stops early ("stopped") or is interrupted ("interrupted"), then releases
-- it (in toggle mode: a short press, then waits for the end). A refused press returns the
-- "refused" event; a press that resumes a paused step waits for that step's end.
global("step", function(button, timeout)
  ensure()
  local first = sim_event_count() + 1
  if not sim_key(button, true) then error("step: '" .. button .. "' is already down", 2) end
  if sim_scene().mode == "toggle" then
    tick()
    sim_key(button, false)
  end
  local name, ended
  wait_until(function()
    for _, e in ipairs(sim_events(first)) do
      if not name then
        if e.kind == "refused" then
          ended = e
          return true
        end
        if e.kind == "start" or e.kind == "resume" then name = e.detail end
      elseif (e.detail == name or e.detail:sub(1, #name + 2) == name .. ": ") and
             (e.kind == "end" or e.kind == "stopped" or e.kind == "interrupted") then
        ended = e
        return true
      end
    end
    return false
  end, timeout, "the end of the step '" .. button .. "' started")
  if sim_is_down(button) then sim_key(button, false) end
  return ended
end)

-- expect.*: expectations checked at the end of the run against its contacts and safety stops
-- (names and patterns: docs/lua-api.md); each lands in the report's `expectations`, and a failed
-- one makes `feedsim run` exit non-zero. Declare them any time (usually first).
local expect = {}
-- No pair matching (a, b) (either order) ever touched.
function expect.no_contact(a, b) sim_expect("no_contact", a, b) end
-- Some pair matching (a, b) touched; with opts.during, while the sequencer was in that state.
function expect.contact(a, b, opts) sim_expect("contact", a, b, nil, opts and opts.during) end
-- Pairs matching (a, b) never pressed harder than `newtons`.
function expect.max_force(a, b, newtons) sim_expect("max_force", a, b, newtons) end
-- Pairs matching (a, b) never overlapped by more than `metres`.
function expect.max_penetration(a, b, metres) sim_expect("max_penetration", a, b, metres) end
-- The safety monitor never stopped the arm / did stop it at least once.
function expect.no_safety_stop() sim_expect("no_safety_stop") end
-- The limit of a food expectation: a number, or an error naming the expectation.
local function limit(name, v)
  if type(v) ~= "number" then error("expect." .. name .. ": the limit must be a number (got " .. type(v) .. ")", 3) end
  return v
end
-- at least n particles delivered to the mouth by the end
function expect.food_delivered_at_least(n)
  sim_expect("food_delivered_at_least", nil, nil, limit("food_delivered_at_least", n))
end
-- at most this share (0..1) of the initial food spilled (table, floor)
function expect.max_spilled(share) sim_expect("max_spilled", nil, nil, limit("max_spilled", share)) end
-- at most this share (0..1) of the initial food neither delivered nor spilled (left on the plate, spoon or face)
function expect.max_left(share) sim_expect("max_left", nil, nil, limit("max_left", share)) end
-- at least this share (0..1) of the bites attempted delivered at least one particle (and one was attempted)
function expect.min_successful_bites(share)
  sim_expect("min_successful_bites", nil, nil, limit("min_successful_bites", share))
end
function expect.safety_stop() sim_expect("safety_stop") end
global("expect", expect)

-- The engine's side: begin(chunk) makes the scenario's main chunk the coroutine; step() resumes
-- it once and answers whether it has finished. Its errors carry the scenario's traceback.
local co
function api.begin(chunk) co = coroutine.create(chunk) end

function api.step()
  if coroutine.status(co) == "dead" then return true end
  local ok, err = coroutine.resume(co)
  if not ok then error(sim_traceback(co, err), 0) end
  return coroutine.status(co) == "dead"
end

return api
