fleet_test(core_test SOURCES diagnostic_test.cpp grid_test.cpp content_hash_test.cpp csv_test.cpp
          DEPS fleet::core)
