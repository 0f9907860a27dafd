fleet_test(collision_test SOURCES track_test.cpp collision_check_test.cpp DEPS fleet::coordination)
fleet_test(diagram_test SOURCES diagram_test.cpp DEPS fleet::coordination)
fleet_test(prioritised_test SOURCES prioritised_test.cpp DEPS fleet::coordination)
fleet_test(team_test SOURCES team_coordination_test.cpp DEPS fleet::coordination)
