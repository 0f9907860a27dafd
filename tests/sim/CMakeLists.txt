fleet_test(expectations_test SOURCES expectations_test.cpp DEPS fleet::sim)
fleet_test(simulation_test SOURCES simulation_test.cpp DEPS fleet::sim fleet::world)
fleet_test(detour_test SOURCES detour_test.cpp DEPS fleet::sim fleet::world)
