fleet_test(physics_test
  SOURCES obstacle_blocks_test.cpp physics_world_test.cpp
  DEPS fleet::physics fleet::world)
