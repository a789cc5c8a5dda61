name: corridor
classes: [person]
world:
  maze: {rows: 1, cols: 5}
objects:
  - {id: p, class: person, position_m: [7.5, 1.25, 0]}
bounds_max_m: [12.5, 2.5, 2.5]
start_m: [1.25, 1.25, 1.2]
mission_s: 60
