-- The feeding mode's entry point: the engine (engine/src/session/sequencer_host.cpp) runs this
-- file once and calls the functions of the table it returns: key(name, down) for every button or
-- jog key event, tick() once per control tick (100 Hz), and safety_stop(detail) when the engine's
-- safety monitor has stopped the arm.
local host = require("feeding.host")
local Sequencer = require("feeding.sequencer")

local seq = Sequencer.new(host.config())

return {
  key = function(name, down) seq:key(name, down) end,
  tick = function() seq:tick() end,
  safety_stop = function(detail) seq:safety_stop(detail) end,
}
