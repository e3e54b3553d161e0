-- The feeding sequencer (paper Sections III-IV): the three buttons and the jog keys in, steps
-- (steps.lua) and recordings (record.lua) out. Read this file top to bottom to see what every
-- press does; docs/feeding-mode.md maps it to the paper.
--
-- Where the arm is between steps (the "position") decides what the next press does:
--   idle       nothing done yet          at_plate   spoon at a scoop target (after to_plate, go_back)
--   scooped    after the scoop           at_mouth   spoon at the mouth
--   at_bottom  pusher at the plate's bottom, facing left      regrouped  after the regrouping
-- Eat runs the eating cycle one step a press: idle/at_mouth/at_bottom/regrouped -> to_plate,
-- at_plate -> scoop, scooped -> to_mouth. Gather counts consecutive Gather steps: the first is
-- go_back (to the plate), the second to_bottom, the third regroup; any Eat step resets the count.
-- Hold mode: a step runs while its button is held; releasing pauses it, pressing again resumes.
-- Toggle mode: a press starts a step, any button press while it runs pauses it, the step's own
-- button resumes it. Gather on an Eat step interrupts it and goes back to the plate (hold mode:
-- running or paused; toggle mode: paused). Record works only while the arm is still; an edge
-- point that spoils the plate fit is refused, and Record held user.clear_hold_s at the edge
-- clears the edge points. Jog keys move the arm while held, only between steps.
local arm = require("feeding.arm")
local host = require("feeding.host")
local record = require("feeding.record")
local steps = require("feeding.steps")
local vec = require("feeding.vec")

local Sequencer = {}
Sequencer.__index = Sequencer

local NEXT_EAT = { idle = "to_plate", at_mouth = "to_plate", at_bottom = "to_plate", regrouped = "to_plate",
                   at_plate = "scoop", scooped = "to_mouth" }
local GATHER_STEPS = { "go_back", "to_bottom", "regroup" }
local BUTTON_OF = { to_plate = "eat", scoop = "eat", to_mouth = "eat", go_back = "gather", to_bottom = "gather",
                    regroup = "gather" }
local POSITION_AFTER = { to_plate = "at_plate", scoop = "scooped", to_mouth = "at_mouth", go_back = "at_plate",
                         to_bottom = "at_bottom", regroup = "regrouped" }
local JOG_AXES = { x = 1, y = 2, z = 3, rx = 4, ry = 5, rz = 6 }

-- A new sequencer with the scene's user settings (host.config()); the recorded mouth and plate
-- come from the user profile when it has them (Section III.A.1).
function Sequencer.new(config)
  local self = setmetatable({}, Sequencer)
  self.config = config
  self.position = "idle"
  self.step = nil          -- the active step: { name, button, co }
  self.paused = false      -- the active step is paused
  self.moved = false       -- the active step has queued a motion
  self.gather_count = 0    -- consecutive Gather steps done
  self.cycles = 0          -- eating cycles completed (to_mouth done)
  self.cycle_target = 0    -- index into the scoop pattern
  self.jog = {}            -- jog keys held: name -> true
  self.plate = nil         -- { centre, floor_z, radius? }
  self.mouth = nil         -- { xyz, rpy }
  self.home = arm.tip("spoon")  -- the spoon where the session starts (the arm's home): a via pose for to_plate
  self.edges = {}          -- inner-edge points recorded (the ones the fit accepted)
  self.centre_press = nil  -- { centre, floor_z } of the last centre press (or the profile's centre)
  self.edge_press_t = nil  -- when the Record press now held registered an edge point (s)
  local p = config.profile
  if p.mouth then
    self.mouth = { xyz = p.mouth, rpy = p.mouth_rpy }
    host.emit("profile", "mouth " .. vec.text(p.mouth) .. " from " .. p.file)
  end
  if p.plate_centre then
    self.plate = { centre = p.plate_centre, floor_z = p.plate_centre[3], radius = p.plate_radius }
    self.centre_press = { centre = vec.copy(p.plate_centre), floor_z = p.plate_centre[3] }
    host.emit("profile", "plate centre " .. vec.text(p.plate_centre) .. " from " .. p.file)
  end
  self:report()
  host.set_state(self.position)
  return self
end

-- Keeps the host's copy of what was recorded (and the user profile) up to date.
function Sequencer:report()
  local ok, why = host.set_record{
    mouth = self.mouth and self.mouth.xyz, mouth_rpy = self.mouth and self.mouth.rpy,
    plate_centre = self.plate and self.plate.centre, plate_radius = self.plate and self.plate.radius,
    edge_points = #self.edges }
  if not ok then host.emit("error", "profile not saved: " .. why) end
end

function Sequencer:refuse(why) host.emit("refused", why) end

-- What a step needs before it can start; nil when it can, else why not.
function Sequencer:missing(name)
  if name == "to_plate" or name == "scoop" or name == "to_mouth" then
    local need = {}
    if not self.plate then need[#need + 1] = "the plate (Record with the pusher pointing down at its centre, or 3 edge points)" end
    if not self.mouth then need[#need + 1] = "the mouth (Record with the spoon at the mouth)" end
    if #need > 0 then return "Eat needs " .. table.concat(need, " and ") end
  elseif name == "go_back" then
    if not self.plate then return "Gather needs the plate: record it first" end
    if not self.mouth then return "Gather needs the mouth (for the scoop heading): record it first" end
  elseif not (self.plate and self.plate.radius) then
    return "Gather needs the plate's inner radius: record 3 points on the inner edge first"
  elseif not self.mouth then
    return "Gather needs the mouth (the plate's bottom faces it): record it first"
  end
  return nil
end

-- Resumes the active step once; handles its end.
function Sequencer:resume_step()
  local step = self.step
  local ok, done, why = coroutine.resume(step.co, self)
  if not ok then error(host.traceback(step.co, done), 0) end
  if coroutine.status(step.co) ~= "dead" then return end
  self.step = nil
  self.paused = false
  if done then
    self.position = POSITION_AFTER[step.name]
    if step.name == "to_mouth" then self.cycles = self.cycles + 1 end
    if step.button == "gather" then
      self.gather_count = step.name == "regroup" and 0 or self.gather_count + 1
    end
    host.emit("end", step.name)
  elseif not self.moved then
    host.emit("refused", step.name .. ": " .. tostring(why))
  else
    host.emit("stopped", step.name .. ": " .. tostring(why))
  end
  host.set_state(self.position)
end

-- Starts step `name`; `interrupting`: the arm may still be moving (go_back after another step).
function Sequencer:start(name, interrupting)
  local why = self:missing(name)
  if why then return self:refuse(why) end
  if BUTTON_OF[name] == "eat" then self.gather_count = 0 end
  self.step = { name = name, button = BUTTON_OF[name], co = coroutine.create(steps[name]) }
  self.paused = false
  self.moved = interrupting or false
  if not interrupting then arm.resume() end  -- a step starts unpaused
  host.set_state(name)
  self:resume_step()  -- plans and queues the first motion now
  if self.step then host.emit("start", name) end
end

function Sequencer:pause()
  self.paused = true
  arm.pause()
  host.emit("pause", self.step.name)
end

function Sequencer:resume()
  self.paused = false
  arm.resume()
  host.emit("resume", self.step.name)
end

-- Gather on an Eat step: drop it and go back to the plate (go_back first brings the arm to rest
-- along the interrupted step's path).
function Sequencer:go_back_now()
  local name = self.step.name
  self.step = nil
  host.emit("interrupted", name)
  self.gather_count = 0
  self:start("go_back", true)
end

-- An edge point joins the plate fit only when the fit with it stays within user.fit_max_rms (a
-- stray press cannot move the plate); without a centre press the floor is the edge points' mean
-- height minus user.edge_height, the height the user records them at.
function Sequencer:record_edge(point)
  local edges = {}
  for i, e in ipairs(self.edges) do edges[i] = e end
  edges[#edges + 1] = vec.copy(point)
  local n = #edges
  if n < 3 then
    self.edges = edges
    host.emit("recorded", string.format("edge point %d %s", n, vec.text(point)))
    return host.emit("refused", string.format("plate fit: %d edge point%s, 3 needed", n, n == 1 and "" or "s"))
  end
  local cfg = self.config
  local fit, why = host.fit_circle(edges)
  if fit and fit.rms > cfg.fit_max_rms then
    fit, why = nil, string.format("the fit with it has an rms residual of %.1f mm > %.1f mm (user.fit_max_rms)",
                                  fit.rms * 1000, cfg.fit_max_rms * 1000)
  end
  if not fit then
    return host.emit("refused", string.format(
      "plate fit: edge point %d %s refused: %s; the plate stays as it was (Record held %g s at the edge clears the edge points)",
      n, vec.text(point), why, cfg.clear_hold_s))
  end
  self.edges = edges
  host.emit("recorded", string.format("edge point %d %s", n, vec.text(point)))
  local floor_z = self.centre_press and self.centre_press.floor_z
  if not floor_z then
    floor_z = -cfg.edge_height
    for _, e in ipairs(edges) do floor_z = floor_z + e[3] / n end
  end
  self.plate = { centre = { fit.centre[1], fit.centre[2], floor_z }, floor_z = floor_z, radius = fit.radius, fitted = true }
  host.emit("fitted", string.format("plate centre %s radius %.4f m (rms %.2f mm, %d points)",
                                    vec.text(self.plate.centre), fit.radius, fit.rms * 1000, n))
end

-- A long Record press at the edge: the edge points go, and with them the radius and centre
-- their fit gave (a centre press's centre and floor stay; a plate from the profile stays).
function Sequencer:clear_edges()
  local n = #self.edges
  self.edges = {}
  if self.plate and self.plate.fitted then
    local c = self.centre_press
    self.plate = c and { centre = vec.copy(c.centre), floor_z = c.floor_z } or nil
  end
  host.emit("cleared", string.format("%d edge point%s (Record held %g s)%s", n, n == 1 and "" or "s",
                                     self.config.clear_hold_s, self.plate and "" or "; record the plate again"))
  self:report()
end

function Sequencer:record()
  local floor_z = self.plate and self.plate.floor_z or self.config.table_z
  local kind, point = record.classify(arm.tip("spoon"), arm.tip("pusher"), self.config, floor_z)
  if kind == "mouth" then
    local spoon = arm.tip("spoon")
    self.mouth = { xyz = vec.copy(point), rpy = spoon.rpy }
    host.emit("recorded", "mouth " .. vec.text(point))
  elseif kind == "plate" then
    local radius = self.plate and self.plate.radius
    self.centre_press = { centre = vec.copy(point), floor_z = point[3] }
    self.plate = { centre = vec.copy(point), floor_z = point[3], radius = radius, fitted = self.plate and self.plate.fitted }
    host.emit("recorded", "plate centre " .. vec.text(point))
  else
    self.edge_press_t = host.now()  -- held long enough, its release clears the edge points
    self:record_edge(point)
  end
  self:report()
end

function Sequencer:press(button)
  local step = self.step
  if step then
    if not self.paused and self.config.mode == "toggle" then return self:pause() end
    if button == "gather" and step.button == "eat" then return self:go_back_now() end
    if not self.paused then
      if button == "record" then return self:refuse("Record while the arm is moving: release the button first") end
      return self:refuse(button .. ": " .. step.name .. " is running")
    end
    if button == step.button then return self:resume() end
    if button == "record" then return self:refuse("Record while a step is paused: finish it first") end
    return self:refuse(button .. ": " .. step.name .. " is paused; press " .. step.button .. " to go on")
  end
  if next(self.jog) then
    return self:refuse(button .. " while jogging: release the jog keys first")
  end
  if button == "record" then
    if arm.busy() then return self:refuse("Record while the arm is moving") end
    return self:record()
  elseif button == "eat" then
    return self:start(NEXT_EAT[self.position])
  else
    return self:start(GATHER_STEPS[self.gather_count + 1])
  end
end

function Sequencer:release(button)
  if button == "record" then
    local t = self.edge_press_t
    self.edge_press_t = nil
    if t and host.now() - t >= self.config.clear_hold_s - 1e-9 then self:clear_edges() end
    return
  end
  if self.config.mode == "hold" and self.step and not self.paused and button == self.step.button then
    self:pause()
  end
end

function Sequencer:jog_key(name, down)
  if down then
    if self.step then return self:refuse(name .. ": jogging is for placing the arm between steps") end
    self.jog[name] = true
  else
    if not self.jog[name] then return end
    self.jog[name] = nil
  end
  local twist = { 0, 0, 0, 0, 0, 0 }
  for key in pairs(self.jog) do
    local sign, axis = key:sub(4, 4), key:sub(5)
    twist[JOG_AXES[axis]] = twist[JOG_AXES[axis]] + (sign == "+" and 1 or -1)
  end
  local v, w = self.config.jog_speed, self.config.jog_angular_speed
  arm.jog{ v = { twist[1] * v, twist[2] * v, twist[3] * v }, w = { twist[4] * w, twist[5] * w, twist[6] * w },
           frame = self.config.jog_frame }
  host.set_state(next(self.jog) and "jog" or self.position)
end

-- A key event from the user: name is "eat", "gather", "record" or "jog+x" ... "jog-rz".
function Sequencer:key(name, down)
  if name:sub(1, 3) == "jog" then return self:jog_key(name, down) end
  if down then self:press(name) else self:release(name) end
end

-- The engine's safety monitor stopped the arm (it has dropped the running motion and backs the
-- arm off the user): the running step ends as stopped, and jogging ends until the jog keys are
-- pressed again.
function Sequencer:safety_stop(detail)
  if self.step then
    host.emit("stopped", self.step.name .. ": safety stop: " .. detail)
    self.step = nil
    self.paused = false
  end
  self.jog = {}
  host.set_state(self.position)
end

-- One control tick: the active step goes on.
function Sequencer:tick()
  if self.step then self:resume_step() end
end

return Sequencer
