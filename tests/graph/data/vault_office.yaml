# A test office: a room with a door, and a vault with none. The key lies in the vault: no robot
# can reach it, so its task must end FAILED by the failure budget, and the pen's be delivered.
name: vault
walls:
  - [0, 0, 12, 0]
  - [12, 0, 12, 6]
  - [12, 6, 0, 6]
  - [0, 6, 0, 0]
  # the corridor's north wall, with a door into the room and none into the vault
  - [0, 2, 2, 2]
  - [3, 2, 12, 2]
  - [6, 2, 6, 6]
rooms:
  - {name: corridor, polygon: [[0, 0], [12, 0], [12, 2], [0, 2]]}
  - {name: room, polygon: [[0, 2], [6, 2], [6, 6], [0, 6]]}
  - {name: vault, polygon: [[6, 2], [12, 2], [12, 6], [6, 6]]}
doors:
  - {name: room_door, rooms: [room, corridor], segment: [2, 2, 3, 2]}
regions:
  - {name: hall, room: corridor, mean: [6.0, 1.0], covariance: [[0.8, 0], [0, 0.06]]}
  - {name: desk, room: room, mean: [3.0, 4.0], covariance: [[0.12, 0], [0, 0.12]]}
  - {name: safe, room: vault, mean: [9.0, 4.0], covariance: [[0.12, 0], [0, 0.12]]}
people:
  - id: alice
    prior: {desk: 1.0}
    transitions:
      period_s: 1.0
      from:
        desk: {}
objects:
  - {id: key, prior: {safe: 1.0}}
  - {id: pen, prior: {desk: 0.5, hall: 0.5}}
robot:
  start: [6.0, 1.0, 0.0]
