# Two deliveries in the second office.
office: twin_corridor
seed: 5
tasks:
  - {object: toner, person: frank, priority: 6}
  - {object: folder, person: erin, priority: 2}
