# The thesis' example (7.5.2): two tasks. The robot starts beside the meeting room, where the second
# (lower-priority) task's object and person are; the first task's are in the lab, at the other end
# of the office. The manual policy serves the first task first and crosses the office twice; a
# policy that does the second task first, where it stands, crosses once.
office: default
seed: 21
objects: [book, marker]
robot_start: [21.5, 1.0, 1.5708]
initial_regions:
  book: lab_bench
  alice: lab_desk
  marker: meeting_whiteboard
  dave: meeting_table
  bob: office_a_desk
  carol: office_b_desk
tasks:
  - {object: book, person: alice, priority: 8}
  - {object: marker, person: dave, priority: 2}
