# Benchmark world (issue 15, rounds after repairs): 100 robots with seeded far-apart tasks on
# Berlin_1_256 and 30 seeded 3 x 3 blocks dropped between t = 2 and 150 s (BENCHMARKS.md).
name: berlin100_drops_2
map: {movingai: ../../tests/data/movingai/Berlin_1_256.map}
events:
  - {at: 16.49, drop: {rect: [66, 149, 68, 151]}}
  - {at: 94.69, drop: {rect: [175, 67, 177, 69]}}
  - {at: 78.76, drop: {rect: [17, 44, 19, 46]}}
  - {at: 78.55, drop: {rect: [140, 177, 142, 179]}}
  - {at: 81.55, drop: {rect: [153, 21, 155, 23]}}
  - {at: 57.12, drop: {rect: [206, 234, 208, 236]}}
  - {at: 125.02, drop: {rect: [185, 32, 187, 34]}}
  - {at: 119.87, drop: {rect: [28, 233, 30, 235]}}
  - {at: 90.65, drop: {rect: [106, 33, 108, 35]}}
  - {at: 46.61, drop: {rect: [241, 140, 243, 142]}}
  - {at: 130.61, drop: {rect: [99, 139, 101, 141]}}
  - {at: 137.69, drop: {rect: [196, 177, 198, 179]}}
  - {at: 36.17, drop: {rect: [164, 122, 166, 124]}}
  - {at: 121.88, drop: {rect: [248, 166, 250, 168]}}
  - {at: 51.51, drop: {rect: [226, 215, 228, 217]}}
  - {at: 146.22, drop: {rect: [82, 244, 84, 246]}}
  - {at: 16.67, drop: {rect: [241, 234, 243, 236]}}
  - {at: 21.72, drop: {rect: [25, 227, 27, 229]}}
  - {at: 39.13, drop: {rect: [174, 170, 176, 172]}}
  - {at: 78.85, drop: {rect: [47, 199, 49, 201]}}
  - {at: 52.78, drop: {rect: [54, 127, 56, 129]}}
  - {at: 16.80, drop: {rect: [140, 40, 142, 42]}}
  - {at: 11.08, drop: {rect: [220, 90, 222, 92]}}
  - {at: 42.26, drop: {rect: [116, 26, 118, 28]}}
  - {at: 36.89, drop: {rect: [27, 60, 29, 62]}}
  - {at: 23.64, drop: {rect: [117, 26, 119, 28]}}
  - {at: 63.39, drop: {rect: [126, 198, 128, 200]}}
  - {at: 53.21, drop: {rect: [97, 32, 99, 34]}}
  - {at: 114.66, drop: {rect: [150, 24, 152, 26]}}
  - {at: 76.43, drop: {rect: [5, 72, 7, 74]}}
scenario: {random: {agents: 100, seed: 2, min_distance: 100}}
coordination: {strategy: combined}
sim: {dt: 0.05, max_time: 600}
