local s = ("ab"):rep(50)
for w in s:gmatch("a(b)") do end
return s:match("^(a-)b"), ("key = value"):match("^%s*(%w+)%s*=%s*(.-)%s*$"), utf8.char(72, 228), select("#", load("return 1, 2")())
