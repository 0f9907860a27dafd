fleet_test(comms_test SOURCES message_bus_test.cpp DEPS fleet::comms)
