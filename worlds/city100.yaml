# Issue 15: a hundred robots with seeded random far-apart tasks on the MovingAI city map
# Berlin_1_256 (256 x 256). Every robot plans its own D* path; the team coordinates once at
# t = 0 (nothing is hidden, so nobody repairs). The scaling benchmark runs this map with
# 10 to 1000 robots (scripts/scaling_benchmark.sh).
name: city100
map: {movingai: ../tests/data/movingai/Berlin_1_256.map}
scenario: {random: {agents: 100, seed: 1, min_distance: 100}}
coordination: {strategy: combined}
sim: {dt: 0.05, max_time: 600}
render: {width: 640, height: 640, fps: 2, view: top, labels: false}
expect: {status: ok, all_arrive: true, robot_robot_contacts: 0}
