# A second office with a different layout: four rooms on both sides of a corridor, and a door
# between the two southern rooms. 20 m x 12 m. Map frame (REP-103), metres.
name: twin_corridor
walls:
  - [0, 0, 20, 0]
  - [20, 0, 20, 12]
  - [20, 12, 0, 12]
  - [0, 12, 0, 0]
  # corridor south wall (doors at x 4-5 and 15-16)
  - [0, 5, 4, 5]
  - [5, 5, 15, 5]
  - [16, 5, 20, 5]
  # corridor north wall (doors at x 6-7 and 13-14)
  - [0, 7, 6, 7]
  - [7, 7, 13, 7]
  - [14, 7, 20, 7]
  # between the southern rooms (door at y 1-2), and between the northern rooms
  - [10, 0, 10, 1]
  - [10, 2, 10, 5]
  - [10, 7, 10, 12]
rooms:
  - {name: corridor, polygon: [[0, 5], [20, 5], [20, 7], [0, 7]]}
  - {name: south_west, polygon: [[0, 0], [10, 0], [10, 5], [0, 5]]}
  - {name: south_east, polygon: [[10, 0], [20, 0], [20, 5], [10, 5]]}
  - {name: north_west, polygon: [[0, 7], [10, 7], [10, 12], [0, 12]]}
  - {name: north_east, polygon: [[10, 7], [20, 7], [20, 12], [10, 12]]}
doors:
  - {name: sw_door, rooms: [south_west, corridor], segment: [4, 5, 5, 5]}
  - {name: se_door, rooms: [south_east, corridor], segment: [15, 5, 16, 5]}
  - {name: nw_door, rooms: [north_west, corridor], segment: [6, 7, 7, 7]}
  - {name: ne_door, rooms: [north_east, corridor], segment: [13, 7, 14, 7]}
  - {name: south_link, rooms: [south_west, south_east], segment: [10, 1, 10, 2]}
regions:
  - {name: corridor_w, room: corridor, mean: [3.0, 6.0], covariance: [[1.0, 0], [0, 0.06]]}
  - {name: corridor_e, room: corridor, mean: [17.0, 6.0], covariance: [[1.0, 0], [0, 0.06]]}
  - {name: sw_desk, room: south_west, mean: [2.0, 2.0], covariance: [[0.2, 0], [0, 0.2]]}
  - {name: sw_table, room: south_west, mean: [7.0, 3.0], covariance: [[0.3, 0.1], [0.1, 0.2]]}
  - {name: se_desk, room: south_east, mean: [17.0, 1.5], covariance: [[0.2, 0], [0, 0.1]]}
  - {name: se_lounge, room: south_east, mean: [13.0, 3.2], covariance: [[0.3, 0], [0, 0.2]]}
  - {name: nw_desk, room: north_west, mean: [2.0, 10.5], covariance: [[0.2, 0], [0, 0.1]]}
  - {name: nw_printer, room: north_west, mean: [8.8, 8.0], covariance: [[0.05, 0], [0, 0.05]]}
  - {name: ne_desk, room: north_east, mean: [18.0, 10.5], covariance: [[0.15, 0], [0, 0.1]]}
  - {name: ne_table, room: north_east, mean: [14.0, 9.8], covariance: [[0.4, 0], [0, 0.3]]}
people:
  - id: erin
    prior: {sw_desk: 0.7, nw_printer: 0.3}
    transitions:
      period_s: 1.0
      from:
        sw_desk: {sw_table: 0.005, nw_printer: 0.003}
        sw_table: {sw_desk: 0.01}
        nw_printer: {sw_desk: 0.02}
  - id: frank
    prior: {se_desk: 0.6, se_lounge: 0.4}
    transitions:
      period_s: 1.0
      from:
        se_desk: {se_lounge: 0.005, ne_table: 0.003}
        se_lounge: {se_desk: 0.008, sw_table: 0.002}
        ne_table: {se_desk: 0.01}
        sw_table: {se_lounge: 0.01}
  - id: grace
    prior: {ne_desk: 0.8, corridor_e: 0.2}
    transitions:
      period_s: 1.0
      from:
        ne_desk: {corridor_e: 0.004, ne_table: 0.004}
        corridor_e: {ne_desk: 0.02}
        ne_table: {ne_desk: 0.01}
objects:
  - {id: toner, prior: {nw_printer: 1.0}}
  - {id: keys, prior: {corridor_w: 0.5, sw_table: 0.5}}
  - {id: folder, prior: {ne_table: 0.6, se_lounge: 0.4}}
  # Seven more, so that generated scenarios can ask for up to ten deliveries (bench/delivery.py).
  - {id: paper, prior: {nw_printer: 0.7, nw_desk: 0.3}}
  - {id: cable, prior: {se_desk: 0.5, ne_desk: 0.5}}
  - {id: cup, prior: {sw_table: 0.6, se_lounge: 0.4}}
  - {id: phone, prior: {sw_desk: 0.5, corridor_e: 0.5}}
  - {id: binder, prior: {nw_desk: 0.6, ne_table: 0.4}}
  - {id: lamp, prior: {se_lounge: 0.7, sw_table: 0.3}}
  - {id: tape, prior: {corridor_w: 0.4, corridor_e: 0.3, nw_printer: 0.3}}
robot:
  start: [10.0, 6.0, 0.0]
