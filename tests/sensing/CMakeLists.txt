fleet_test(sensing_test SOURCES sensor_test.cpp DEPS fleet::sensing)
