fleet_test(core_test SOURCES diagnostic_test.cpp grid_test.cpp content_hash_test.cpp csv_test.cpp
          thread_pool_test.cpp atomic_file_test.cpp shortest_number_test.cpp
          polyline_test.cpp vec2_test.cpp safe_file_name_test.cpp
          DEPS fleet::core)
