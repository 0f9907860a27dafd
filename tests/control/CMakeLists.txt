fleet_test(control_test SOURCES path_follower_test.cpp DEPS fleet::control)
