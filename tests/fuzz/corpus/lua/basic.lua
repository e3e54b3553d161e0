local t = {}
for i = 1, 100 do t[#t + 1] = tostring(i) end
local s = table.concat(t, ",")
return s:find("5", 1, true), s:gsub("%d+", "x"), string.format("%q", s:sub(1, 10))
