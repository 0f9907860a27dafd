coordination: {max_exact_robots: 9}
