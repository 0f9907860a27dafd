robots:
  - name: Jay
    start: [0, 0]
    goal: [20, 20]
    start: [1, 1]
