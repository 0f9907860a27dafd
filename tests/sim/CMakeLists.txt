fleet_test(expectations_test SOURCES expectations_test.cpp DEPS fleet::sim)
fleet_test(simulation_test SOURCES simulation_test.cpp DEPS fleet::sim fleet::world)
fleet_test(team_planning_test SOURCES team_planning_test.cpp DEPS fleet::sim fleet::world)
fleet_test(schedule_recorder_test SOURCES schedule_recorder_test.cpp DEPS fleet::sim fleet::world)
