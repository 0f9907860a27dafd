name: random
grid: {width: 12, height: 9}
obstacles:
