expect:
  robots:
    Zebedee: {reaches_goal: true}
