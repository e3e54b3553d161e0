-- The smallest plate (8 cm inner radius): see lib/plate_meal.lua.
require("lib.plate_meal")(0.08)
