-- 3-vectors as {x, y, z} tables: the few operations the sequencer needs.
local vec = {}

function vec.add(a, b) return { a[1] + b[1], a[2] + b[2], a[3] + b[3] } end
function vec.sub(a, b) return { a[1] - b[1], a[2] - b[2], a[3] - b[3] } end
function vec.scale(a, s) return { a[1] * s, a[2] * s, a[3] * s } end
function vec.norm(a) return math.sqrt(a[1] * a[1] + a[2] * a[2] + a[3] * a[3]) end
function vec.dist(a, b) return vec.norm(vec.sub(a, b)) end
function vec.copy(a) return { a[1], a[2], a[3] } end
-- "(0.500, -0.050, 0.746)": for event details.
function vec.text(a) return string.format("(%.3f, %.3f, %.3f)", a[1], a[2], a[3]) end

return vec
