grid:
  width: 5
  height: 5
robots:
  - &base
    name: a
    start: [0, 0]
    goal: [4, 4]
    speed: +2
  - name: b
    start: [4, 0]
    goal: [0, 4]
    speed: 1e0
