# The default office: five rooms on a corridor, as in the thesis (ch. 7.5). 25 m x 8 m.
# Map frame (REP-103): x east, y north, metres; origin at the south-west corner.
name: default
walls:
  # outer walls
  - [0, 0, 25, 0]
  - [25, 0, 25, 8]
  - [25, 8, 0, 8]
  - [0, 8, 0, 0]
  # the corridor's north wall, with a 1 m door into each room
  - [0, 2, 2, 2]
  - [3, 2, 7, 2]
  - [8, 2, 12, 2]
  - [13, 2, 17, 2]
  - [18, 2, 22, 2]
  - [23, 2, 25, 2]
  # walls between the rooms
  - [5, 2, 5, 8]
  - [10, 2, 10, 8]
  - [15, 2, 15, 8]
  - [20, 2, 20, 8]
rooms:
  - {name: corridor, polygon: [[0, 0], [25, 0], [25, 2], [0, 2]]}
  - {name: lab, polygon: [[0, 2], [5, 2], [5, 8], [0, 8]]}
  - {name: kitchen, polygon: [[5, 2], [10, 2], [10, 8], [5, 8]]}
  - {name: office_a, polygon: [[10, 2], [15, 2], [15, 8], [10, 8]]}
  - {name: office_b, polygon: [[15, 2], [20, 2], [20, 8], [15, 8]]}
  - {name: meeting, polygon: [[20, 2], [25, 2], [25, 8], [20, 8]]}
doors:
  - {name: lab_door, rooms: [lab, corridor], segment: [2, 2, 3, 2]}
  - {name: kitchen_door, rooms: [kitchen, corridor], segment: [7, 2, 8, 2]}
  - {name: office_a_door, rooms: [office_a, corridor], segment: [12, 2, 13, 2]}
  - {name: office_b_door, rooms: [office_b, corridor], segment: [17, 2, 18, 2]}
  - {name: meeting_door, rooms: [meeting, corridor], segment: [22, 2, 23, 2]}
regions:
  - {name: corridor_west, room: corridor, mean: [3.5, 1.0], covariance: [[0.8, 0], [0, 0.06]]}
  - {name: corridor_centre, room: corridor, mean: [12.5, 1.0], covariance: [[0.8, 0], [0, 0.06]]}
  - {name: corridor_east, room: corridor, mean: [21.5, 1.0], covariance: [[0.8, 0], [0, 0.06]]}
  - {name: lab_bench, room: lab, mean: [1.3, 6.5], covariance: [[0.06, 0], [0, 0.25]]}
  - {name: lab_desk, room: lab, mean: [3.7, 4.0], covariance: [[0.12, 0.03], [0.03, 0.12]]}
  - {name: kitchen_table, room: kitchen, mean: [7.5, 5.0], covariance: [[0.2, 0], [0, 0.2]]}
  - {name: kitchen_counter, room: kitchen, mean: [7.0, 7.2], covariance: [[0.3, 0], [0, 0.03]]}
  - {name: office_a_desk, room: office_a, mean: [12.5, 6.8], covariance: [[0.15, 0], [0, 0.05]]}
  - {name: office_a_shelf, room: office_a, mean: [14.2, 3.5], covariance: [[0.03, 0], [0, 0.15]]}
  - {name: office_b_desk, room: office_b, mean: [17.5, 6.8], covariance: [[0.15, 0], [0, 0.05]]}
  - {name: office_b_sofa, room: office_b, mean: [16.0, 3.5], covariance: [[0.1, 0], [0, 0.2]]}
  - {name: meeting_table, room: meeting, mean: [22.5, 5.5], covariance: [[0.5, 0], [0, 0.25]]}
  - {name: meeting_whiteboard, room: meeting, mean: [24.2, 4.0], covariance: [[0.03, 0], [0, 0.2]]}
people:
  - id: alice
    prior: {lab_desk: 0.7, kitchen_table: 0.2, meeting_table: 0.1}
    transitions:
      period_s: 1.0
      from:
        lab_desk: {kitchen_table: 0.004, meeting_table: 0.002, lab_bench: 0.004}
        lab_bench: {lab_desk: 0.01}
        kitchen_table: {lab_desk: 0.008, corridor_west: 0.002}
        meeting_table: {lab_desk: 0.006, corridor_east: 0.002}
        corridor_west: {lab_desk: 0.02, kitchen_table: 0.01}
        corridor_east: {meeting_table: 0.02, lab_desk: 0.01}
  - id: bob
    prior: {office_a_desk: 0.8, kitchen_counter: 0.2}
    transitions:
      period_s: 1.0
      from:
        office_a_desk: {kitchen_counter: 0.004, office_a_shelf: 0.003, corridor_centre: 0.002}
        office_a_shelf: {office_a_desk: 0.02}
        kitchen_counter: {office_a_desk: 0.01}
        corridor_centre: {office_a_desk: 0.02, kitchen_counter: 0.005}
  - id: carol
    prior: {office_b_desk: 0.6, office_b_sofa: 0.2, meeting_table: 0.2}
    transitions:
      period_s: 1.0
      from:
        office_b_desk: {office_b_sofa: 0.004, meeting_table: 0.004, kitchen_table: 0.002}
        office_b_sofa: {office_b_desk: 0.01}
        meeting_table: {office_b_desk: 0.006, meeting_whiteboard: 0.004}
        meeting_whiteboard: {meeting_table: 0.02}
        kitchen_table: {office_b_desk: 0.01}
  - id: dave
    prior: {meeting_table: 0.5, corridor_east: 0.25, corridor_centre: 0.25}
    transitions:
      period_s: 1.0
      from:
        meeting_table: {corridor_east: 0.005, meeting_whiteboard: 0.005}
        meeting_whiteboard: {meeting_table: 0.01}
        corridor_east: {meeting_table: 0.01, corridor_centre: 0.01}
        corridor_centre: {corridor_east: 0.01, corridor_west: 0.005, kitchen_table: 0.005}
        corridor_west: {corridor_centre: 0.01}
        kitchen_table: {corridor_centre: 0.01}
objects:
  - {id: mug, prior: {kitchen_counter: 0.8, kitchen_table: 0.2}}
  - {id: stapler, prior: {office_a_shelf: 1.0}}
  - {id: book, prior: {lab_bench: 0.7, lab_desk: 0.3}}
  - {id: laptop, prior: {office_b_desk: 0.5, meeting_table: 0.5}}
  - {id: parcel, prior: {corridor_west: 0.6, corridor_east: 0.4}}
  # Five more, so that generated scenarios can ask for up to ten deliveries (bench/delivery.py).
  - {id: charger, prior: {office_a_desk: 0.6, lab_desk: 0.4}}
  - {id: umbrella, prior: {corridor_east: 0.5, office_b_sofa: 0.5}}
  - {id: bottle, prior: {kitchen_table: 0.5, meeting_table: 0.3, lab_bench: 0.2}}
  - {id: badge, prior: {office_b_desk: 0.7, corridor_centre: 0.3}}
  - {id: marker, prior: {meeting_whiteboard: 0.8, office_a_shelf: 0.2}}
robot:
  start: [12.5, 1.0, 0.0]
