# Issue 12: fifty robots with random tasks on a 40 x 40 floor with 10% random obstacles
# (generated once with Python's random.Random(12); cells not connected to the rest are left
# out of the tasks). Waiting alone deadlocks most of them; planned in space-time they all
# arrive without touching.
name: dense
grid: {width: 40, height: 40, cell_size: 1.0}
obstacles:
  - {color: gray, cells: [[1, 0], [2, 0], [14, 0], [15, 0], [9, 1], [10, 1], [11, 1], [13, 1], [22, 1], [34, 1], [16, 2], [17, 2], [27, 2], [32, 2], [39, 2], [1, 3], [10, 3], [11, 3], [28, 3], [33, 3], [38, 3], [2, 4], [11, 4], [12, 4], [9, 5], [25, 5], [32, 5], [37, 5], [20, 6], [38, 6], [19, 7], [28, 7], [39, 7], [1, 8], [9, 8], [10, 8], [26, 8], [27, 8], [34, 8], [11, 10], [21, 10], [23, 10], [28, 10], [35, 10], [21, 11], [23, 11], [5, 12], [10, 12], [11, 12], [15, 12], [17, 12], [25, 12], [1, 13], [21, 13], [23, 13], [24, 13], [1, 14], [3, 14], [7, 14], [30, 14], [32, 14], [35, 14], [16, 15], [29, 15], [30, 15], [32, 15], [37, 15], [13, 16], [22, 16], [33, 16], [39, 16], [0, 17], [7, 17], [20, 17], [27, 17], [30, 17], [35, 17], [13, 18], [21, 18], [23, 18], [27, 18], [28, 18], [8, 19], [12, 19], [19, 19], [22, 19], [23, 19], [35, 19], [36, 19], [22, 20], [34, 20], [38, 20], [5, 21], [17, 21], [32, 21], [38, 21], [6, 22], [16, 22], [31, 22], [33, 22], [0, 23], [7, 23], [21, 23], [22, 23], [23, 23], [35, 23], [9, 24], [12, 24], [18, 24], [23, 24], [38, 24], [24, 25], [38, 25], [4, 26], [21, 26], [2, 27], [5, 27], [11, 27], [24, 27], [26, 27], [9, 28], [32, 28], [10, 29], [29, 29], [32, 29], [27, 30], [29, 30], [30, 30], [16, 31], [20, 31], [24, 31], [28, 31], [30, 31], [9, 32], [23, 32], [33, 32], [34, 32], [36, 32], [2, 33], [14, 33], [25, 33], [13, 34], [17, 34], [26, 34], [3, 35], [6, 35], [14, 35], [37, 35], [39, 35], [3, 36], [24, 36], [14, 38], [24, 38], [25, 38], [26, 38], [29, 38], [0, 39], [15, 39], [31, 39], [36, 39]]}
robots:
  - {name: r00, start: [13, 9], goal: [7, 13]}
  - {name: r01, start: [7, 11], goal: [9, 6]}
  - {name: r02, start: [37, 16], goal: [14, 24]}
  - {name: r03, start: [32, 10], goal: [36, 4]}
  - {name: r04, start: [16, 10], goal: [13, 3]}
  - {name: r05, start: [34, 17], goal: [21, 0]}
  - {name: r06, start: [6, 31], goal: [10, 14]}
  - {name: r07, start: [8, 1], goal: [32, 1]}
  - {name: r08, start: [25, 34], goal: [19, 6]}
  - {name: r09, start: [36, 5], goal: [3, 39]}
  - {name: r10, start: [37, 20], goal: [39, 38]}
  - {name: r11, start: [38, 38], goal: [10, 32]}
  - {name: r12, start: [21, 28], goal: [7, 35]}
  - {name: r13, start: [23, 30], goal: [2, 37]}
  - {name: r14, start: [14, 11], goal: [35, 33]}
  - {name: r15, start: [30, 25], goal: [38, 12]}
  - {name: r16, start: [26, 5], goal: [22, 33]}
  - {name: r17, start: [5, 30], goal: [10, 27]}
  - {name: r18, start: [16, 0], goal: [35, 35]}
  - {name: r19, start: [5, 37], goal: [29, 11]}
  - {name: r20, start: [9, 7], goal: [17, 26]}
  - {name: r21, start: [22, 22], goal: [13, 19]}
  - {name: r22, start: [36, 28], goal: [15, 24]}
  - {name: r23, start: [36, 27], goal: [1, 37]}
  - {name: r24, start: [11, 36], goal: [0, 31]}
  - {name: r25, start: [29, 16], goal: [4, 18]}
  - {name: r26, start: [32, 26], goal: [31, 13]}
  - {name: r27, start: [17, 20], goal: [18, 22]}
  - {name: r28, start: [8, 36], goal: [2, 5]}
  - {name: r29, start: [12, 22], goal: [14, 37]}
  - {name: r30, start: [34, 23], goal: [14, 19]}
  - {name: r31, start: [21, 29], goal: [18, 3]}
  - {name: r32, start: [26, 1], goal: [1, 39]}
  - {name: r33, start: [36, 15], goal: [31, 20]}
  - {name: r34, start: [6, 1], goal: [5, 8]}
  - {name: r35, start: [36, 8], goal: [2, 17]}
  - {name: r36, start: [6, 28], goal: [0, 7]}
  - {name: r37, start: [2, 21], goal: [34, 27]}
  - {name: r38, start: [10, 39], goal: [10, 34]}
  - {name: r39, start: [39, 5], goal: [31, 7]}
  - {name: r40, start: [33, 38], goal: [1, 38]}
  - {name: r41, start: [24, 24], goal: [34, 15]}
  - {name: r42, start: [11, 31], goal: [29, 0]}
  - {name: r43, start: [13, 23], goal: [8, 11]}
  - {name: r44, start: [28, 34], goal: [0, 13]}
  - {name: r45, start: [21, 21], goal: [2, 7]}
  - {name: r46, start: [9, 4], goal: [28, 27]}
  - {name: r47, start: [14, 7], goal: [3, 25]}
  - {name: r48, start: [2, 20], goal: [21, 19]}
  - {name: r49, start: [25, 3], goal: [12, 23]}
sim: {max_time: 200}
render: {width: 600, height: 600, fps: 10, view: top}
expect:
  status: ok
  all_arrive: true
  robot_robot_contacts: 0
  robot_obstacle_contacts: 0
