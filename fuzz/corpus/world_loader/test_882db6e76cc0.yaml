expect:
  robots:
    Jay: {}
    Jay: {}
