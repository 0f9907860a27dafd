# A warehouse floor (issue 5): 64x64 cells, eight racks of shelves in two banks with a
# cross-aisle between them, sixteen robots. Eight leave the loading dock on the left for pick
# stations on the right (crossing each other's rows), eight drive from the bottom bays to the
# top bays through the racks' aisles, so the paths meet at the aisle crossings. The conflict
# groups are larger than the exact search's limit, so they are coordinated by prioritised
# planning (see summary.json "groups").
name: warehouse
grid: {width: 64, height: 64, cell_size: 1.0}
obstacles:
  - {rect: [10, 8, 12, 27], color: brown}
  - {rect: [10, 34, 12, 55], color: brown}
  - {rect: [17, 8, 19, 27], color: brown}
  - {rect: [17, 34, 19, 55], color: brown}
  - {rect: [24, 8, 26, 27], color: brown}
  - {rect: [24, 34, 26, 55], color: brown}
  - {rect: [31, 8, 33, 27], color: brown}
  - {rect: [31, 34, 33, 55], color: brown}
  - {rect: [38, 8, 40, 27], color: brown}
  - {rect: [38, 34, 40, 55], color: brown}
  - {rect: [45, 8, 47, 27], color: brown}
  - {rect: [45, 34, 47, 55], color: brown}
  - {rect: [52, 8, 54, 27], color: brown}
  - {rect: [52, 34, 54, 55], color: brown}
robots:
  - {name: Ada, start: [1, 4], goal: [62, 29], speed: 1.0}
  - {name: Ben, start: [1, 12], goal: [62, 32], speed: 1.25}
  - {name: Cleo, start: [1, 20], goal: [62, 40], speed: 1.0}
  - {name: Dan, start: [1, 29], goal: [62, 48], speed: 1.25}
  - {name: Eve, start: [1, 32], goal: [62, 59], speed: 1.0}
  - {name: Finn, start: [1, 40], goal: [62, 4], speed: 1.25}
  - {name: Gus, start: [1, 48], goal: [62, 12], speed: 1.0}
  - {name: Hana, start: [1, 59], goal: [62, 20], speed: 1.25}
  - {name: Ivo, start: [14, 1], goal: [49, 62], speed: 1.25}
  - {name: Jin, start: [21, 1], goal: [56, 62], speed: 1.0}
  - {name: Kai, start: [28, 1], goal: [60, 62], speed: 1.25}
  - {name: Lea, start: [35, 1], goal: [14, 62], speed: 1.0}
  - {name: Max, start: [42, 1], goal: [21, 62], speed: 1.25}
  - {name: Noa, start: [49, 1], goal: [28, 62], speed: 1.0}
  - {name: Oli, start: [56, 1], goal: [35, 62], speed: 1.25}
  - {name: Pia, start: [60, 1], goal: [42, 62], speed: 1.0}
sim: {dt: 0.016666667, max_time: 300}
render: {width: 800, height: 800, fps: 10, view: top}
expect:
  status: ok
  all_arrive: true
  max_makespan: 95.0
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0
