fleet_test(sweep_test
  SOURCES sweep_params_test.cpp sweep_results_test.cpp
          sweep_session_test.cpp
          sweep_best_test.cpp sweep_runner_test.cpp
  DEPS fleet::sweep fleet::world)
