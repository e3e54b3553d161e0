-- Half a second with nothing pressed, for the sweep tests (tests/sweep_test.cpp): fails (an error)
-- when the plate's inner radius is above 0.12 m, so that a sweep has a failing configuration.
expect.no_safety_stop()
wait(0.5)
assert(scene().plate_radius <= 0.12, "plate too large for this test")
