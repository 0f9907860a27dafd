expect:
  max_makespan: 0
  robots: {Jay: {min_replans: 2, max_replans: 2, max_idle_time: 0}}
