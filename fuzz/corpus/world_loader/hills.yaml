# Outdoor terrain (issue 6): Jay crosses a 40x30 field with one round hill in the middle.
# The terrain is worlds/hills_heightmap.png, a 16-bit grayscale heightmap written by
# scripts/make_hills_heightmap.py (a Gaussian hill 5 m high, 3.2 cells wide, centred on
# (20,16); sample units of 0.1 mm). With weights.slope 4 the climb costs more than the walk
# round, so Jay's path bends south round the hill; with weights.slope 0 it runs straight over
# the top (tests/world/hills_world_test.cpp). max_slope 1.5 forbids arcs
# steeper than 1.5 rise over run (56 degrees): the hill's steepest flank is about 0.95, so it
# stays climbable and the limit only guards against cliffs.
name: hills
grid: {width: 40, height: 30, cell_size: 1.0}
terrain:
  heightmap: {png: hills_heightmap.png, scale: 0.0001, offset: 0}
  max_slope: 1.5
robots:
  - {name: Jay, color: red, start: [2, 15], goal: [37, 15]}
weights: {distance: 1.0, slope: 4.0}
render: {width: 800, height: 800, fps: 10, view: perspective}
expect:
  status: ok
  all_arrive: true
  max_makespan: 45
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0
