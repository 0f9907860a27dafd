# Issue 15: a thousand robots with seeded random far-apart tasks on the MovingAI city map
# Berlin_1_256 (256 x 256): the scale target of the scaling benchmark. The team coordinates
# once at t = 0 (nothing is hidden, so nobody repairs).
name: city1000
map: {movingai: ../tests/data/movingai/Berlin_1_256.map}
scenario: {random: {agents: 1000, seed: 1, min_distance: 100}}
coordination: {strategy: combined}
sim: {dt: 0.05, max_time: 600}
render: {width: 640, height: 640, fps: 2, view: top, labels: false, paths: current}
expect: {status: ok, all_arrive: true}
