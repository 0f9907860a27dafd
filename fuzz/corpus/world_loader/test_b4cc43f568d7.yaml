expect:
  robots:
    Jya: {reaches_goal: true}
