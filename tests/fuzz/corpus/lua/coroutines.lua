local co = coroutine.wrap(function(a) local b = coroutine.yield(a + 1) return b * 2 end)
local ok, e = pcall(error, setmetatable({}, { __tostring = function() return "x" end }))
return co(1), co(2), xpcall(function() return math.random(1, 6) end, debug and debug.traceback or tostring)
