name: too_strict
grid: {width: 10, height: 3}
robots:
  - {name: Ana, start: [0, 1], goal: [9, 1]}
expect: {max_makespan: 5, robots: {Ana: {min_replans: 1}}}
