# Benchmark world (issue 15, rounds after repairs): 100 robots with seeded far-apart tasks on
# Berlin_1_256 and 30 seeded 3 x 3 blocks dropped between t = 2 and 150 s (BENCHMARKS.md).
name: berlin100_drops_1
map: {movingai: ../../tests/data/movingai/Berlin_1_256.map}
events:
  - {at: 88.03, drop: {rect: [68, 163, 70, 165]}}
  - {at: 64.94, drop: {rect: [191, 173, 193, 175]}}
  - {at: 143.63, drop: {rect: [200, 84, 202, 86]}}
  - {at: 113.64, drop: {rect: [113, 144, 115, 146]}}
  - {at: 89.97, drop: {rect: [69, 80, 71, 82]}}
  - {at: 136.20, drop: {rect: [186, 173, 188, 175]}}
  - {at: 48.39, drop: {rect: [76, 221, 78, 223]}}
  - {at: 89.29, drop: {rect: [52, 237, 54, 239]}}
  - {at: 110.71, drop: {rect: [241, 44, 243, 46]}}
  - {at: 57.07, drop: {rect: [40, 67, 42, 69]}}
  - {at: 25.82, drop: {rect: [24, 249, 26, 251]}}
  - {at: 24.70, drop: {rect: [131, 53, 133, 55]}}
  - {at: 37.98, drop: {rect: [74, 27, 76, 29]}}
  - {at: 128.65, drop: {rect: [113, 116, 115, 118]}}
  - {at: 92.73, drop: {rect: [65, 23, 67, 25]}}
  - {at: 45.14, drop: {rect: [107, 240, 109, 242]}}
  - {at: 117.27, drop: {rect: [81, 241, 83, 243]}}
  - {at: 110.40, drop: {rect: [220, 105, 222, 107]}}
  - {at: 141.11, drop: {rect: [232, 191, 234, 193]}}
  - {at: 34.46, drop: {rect: [47, 64, 49, 66]}}
  - {at: 149.98, drop: {rect: [29, 160, 31, 162]}}
  - {at: 32.99, drop: {rect: [117, 236, 119, 238]}}
  - {at: 101.78, drop: {rect: [165, 214, 167, 216]}}
  - {at: 120.29, drop: {rect: [179, 80, 181, 82]}}
  - {at: 120.11, drop: {rect: [132, 205, 134, 207]}}
  - {at: 77.82, drop: {rect: [229, 233, 231, 235]}}
  - {at: 58.39, drop: {rect: [92, 6, 94, 8]}}
  - {at: 85.78, drop: {rect: [161, 242, 163, 244]}}
  - {at: 59.62, drop: {rect: [131, 234, 133, 236]}}
  - {at: 103.34, drop: {rect: [193, 34, 195, 36]}}
scenario: {random: {agents: 100, seed: 1, min_distance: 100}}
coordination: {strategy: combined}
sim: {dt: 0.05, max_time: 600}
