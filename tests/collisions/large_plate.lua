-- The largest plate (13 cm inner radius): see lib/plate_meal.lua.
require("lib.plate_meal")(0.13)
