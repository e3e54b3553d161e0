-- A simulated feeding-mode user (issue 17, docs/users.md): initializes the feeding mode with
-- Record (session.user), then eats the default meal with the Eat button, in hold mode, with a
-- person's timing drawn per press and per bite from feeding.PARAMS (seeded by the run's seed):
-- a reaction time before each press; now and then an early release (the step pauses, the user
-- presses again after a reaction time); at the mouth the time to take the food off the spoon;
-- the next spoonful is not brought to the mouth before the last one is swallowed (oral
-- processing). It regroups (three Gather presses) when the centre of the plate runs low or two
-- scoops in a row brought almost nothing, and presses Gather once (go back) to scoop again
-- when a scoop left the spoon empty. A refused press or a stopped step is logged and answered
-- as a person would (press again; go back; give up the meal after too many), never an assert.
--   require("users.feeding").run({ volume_ml = 350 })
-- opts: volume_ml (default 350; `--set food.volume_ml=...` overrides it), passes (regroup passes,
-- 2), max_time_s (the safety cap on simulated time from the start, 3500: the engine stops a run at
-- 3600), params (fields of feeding.PARAMS to
-- replace), regroup (false: never regroup).
local timing = require("users.timing")
local user = require("session.user")
local meal_tuning = require("session.meal_tuning")

local feeding = {}

feeding.PARAMS = {
  reaction = timing.HUMAN.reaction,
  take_off = timing.HUMAN.take_off,
  oral = timing.HUMAN.oral,
  -- an early release of a held button, per step: its probability and when (s after the press)
  early_release_p = 0.05,
  early_release_after = { dist = "uniform", min = 0.3, max = 3 },
  -- the regroup policy: below `low_centre` particles in the central third (about three
  -- spoonfuls), or `poor_in_a_row` scoops in a row with fewer than `poor` particles on the spoon
  low_centre = 60,
  poor = 8,
  poor_in_a_row = 2,
  -- after a regroup, at least this many bites before a low centre makes the user regroup again
  bites_between = 2,
  -- a scoop that left fewer than `empty` particles on the spoon: go back and scoop again
  empty = 1,
}

local EAT_NEXT = { idle = "to_plate", at_mouth = "to_plate", at_bottom = "to_plate", regrouped = "to_plate",
                   at_plate = "scoop", scooped = "to_mouth" }

-- One press of `button` in hold mode, held until the step it starts ends, with a drawn early
-- release (the step pauses; the user presses again after a reaction time). Returns the event
-- that ended it ("end", "stopped", "interrupted", "refused") or a table {kind = "timeout"}.
local function held_step(button, p, tally, timeout)
  if scene().mode ~= "hold" then return step(button, timeout) end
  local first = #events() + 1
  local early = timing.chance(p.early_release_p) and timing.draw(p.early_release_after) or nil
  local t_press, t_end = now(), now() + (timeout or 120)
  hold(button)
  local held = true  -- what this user did (is_down sees a key only from the next tick)
  local function let_go()
    if held then release(button) end
    held = false
  end
  local name
  while true do
    for _, e in ipairs(events(first)) do
      first = e.index + 1
      if not name then
        if e.kind == "refused" then
          let_go()
          return e
        end
        if e.kind == "start" or e.kind == "resume" then name = e.detail end
      elseif (e.detail == name or e.detail:sub(1, #name + 2) == name .. ": ") and
             (e.kind == "end" or e.kind == "stopped" or e.kind == "interrupted") then
        let_go()
        return e
      end
    end
    if now() >= t_end then
      let_go()
      return { kind = "timeout", detail = name or button, t = now() }
    end
    if early and name and now() - t_press >= early then
      early = nil
      let_go()
      log(string.format("user: released %s early (%s pauses)", button, name))
      tally.add("early_release", 0)
      timing.wait(p.reaction, "reaction", tally)
      hold(button)
      held = true
    end
    wait(0.01)
  end
end

local function central_count()
  local f = food()
  return f.central * f.on_plate
end

function feeding.run(opts)
  opts = opts or {}
  local p = timing.params(feeding.PARAMS, opts.params)
  set_scene("food.volume_ml", opts.volume_ml or 350)
  meal_tuning({ passes = opts.passes or 2 })
  local max_time = opts.max_time_s or 3500

  local init = user.initialize()
  log(string.format("user: initialized with %d Record events; eating starts", #init))
  local tally = timing.tally()
  local t0 = now()
  local swallowed_at = now()      -- the mouth is free again (the last bite swallowed)
  local poor, failures, bites, regroups, retries = 0, 0, 0, 0, 0
  local bites_at_regroup = -math.huge
  local bite_times = {}

  -- Presses `button` after a reaction time; handles what came back. True when the step ended.
  local function press(button, why)
    timing.wait(p.reaction, "reaction", tally)
    local e = held_step(button, p, tally)
    if e.kind == "end" then
      failures = 0
      return true, e
    end
    failures = failures + 1
    log(string.format("user: %s (%s): %s %s; pressing on", button, why or "", e.kind, e.detail or ""))
    tally.add(e.kind, 0)
    return false, e
  end

  local function regroup()
    log(string.format("user: regrouping (%.0f particles in the centre, %d poor scoops in a row)", central_count(), poor))
    local done = 0
    local tries = 0
    while done < 3 and tries < 6 do
      tries = tries + 1
      local ok, e = press("gather", "regroup")
      if ok then
        done = done + 1
      elseif e.kind == "refused" then
        break
      end
    end
    regroups, poor, bites_at_regroup = regroups + 1, 0, bites
  end

  while true do
    local f = food()
    -- done as the report counts it (report.md § Pace: at most 10 % of the food neither delivered
    -- nor spilled), so that the meal the user ends has a time to finish
    if f.initial - f.delivered - f.spilled <= 0.10 * f.initial and state() ~= "scooped" then
      log("user: the plate is done")
      break
    end
    if now() >= max_time then
      log(string.format("user: stopping at %.0f s (the time cap)", now()))
      break
    end
    if failures >= 8 then
      log("user: giving up the meal after " .. failures .. " failed presses in a row")
      break
    end
    local st = state()
    if st == "at_mouth" or st == "idle" or st == "at_bottom" or st == "regrouped" then
      local low = central_count() < p.low_centre and bites - bites_at_regroup >= p.bites_between
      if opts.regroup ~= false and st ~= "regrouped" and (low or poor >= p.poor_in_a_row) then
        regroup()
      else
        press("eat", "to the plate")
      end
    elseif st == "at_plate" then
      press("eat", "scoop")
      if state() == "scooped" then
        local got = food().on_spoon
        poor = got < p.poor and poor + 1 or 0
        if got < p.empty then
          retries = retries + 1
          log("user: the spoon came up empty; going back to scoop again")
          press("gather", "go back")
        end
      end
    elseif st == "scooped" then
      -- the last bite swallowed before the next comes to the mouth
      if now() < swallowed_at then
        tally.add("chewing", swallowed_at - now())
        wait(swallowed_at - now())
      end
      local before = food().delivered
      local on_spoon = food().on_spoon
      if press("eat", "to the mouth") then
        local took = timing.wait(p.take_off, "take_off", tally)
        swallowed_at = now() + timing.draw(p.oral)
        f = food()
        local got = f.delivered - before
        bites = bites + 1
        bite_times[#bite_times + 1] = now()
        log(string.format("bite %d: %d particles (%d on the spoon; %d eaten, %d on the plate, %.0f in the centre, %d spilled) at %.1f s, %.1f s at the mouth",
                          bites, got, on_spoon, f.delivered, f.on_plate, central_count(), f.spilled, now(), took))
      end
    else
      -- a jog key left down or a paused step: release what is down, press Eat again
      log("user: in state " .. tostring(st) .. "; pressing Eat")
      press("eat", "from " .. tostring(st))
    end
  end
  local f = food()
  local dt = now() - t0
  log(string.format("meal over: %d of %d particles eaten in %d bites (%d regroupings, %d scoops again) in %.0f s of eating, %.2f bites/min; %d spilled",
                    f.delivered, f.initial, bites, regroups, retries, dt, dt > 0 and bites * 60 / dt or 0, f.spilled))
  log("user's time: " .. tally.summary())
  return { bites = bites, bite_times = bite_times, regroups = regroups, eating_s = dt, t0 = t0 }
end

return feeding
