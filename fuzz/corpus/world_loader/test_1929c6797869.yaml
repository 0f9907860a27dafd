robots:
  - name: Jay
    color: #ff0000
    start: [0, 0]
    goal: [20, 20]
