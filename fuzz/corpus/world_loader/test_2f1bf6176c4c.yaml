map: {movingai: ../maps/none.map}
robots:
  - 