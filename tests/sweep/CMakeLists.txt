fleet_test(sweep_test
  SOURCES sweep_params_test.cpp sweep_results_test.cpp world_overrides_test.cpp
          sweep_session_test.cpp
  DEPS fleet::sweep fleet::world)
