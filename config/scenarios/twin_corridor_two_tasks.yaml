# Two deliveries in the second office.
office: twin_corridor
seed: 5
# The office has more objects (for bench/delivery.py); this scenario keeps these.
objects: [toner, keys, folder]
tasks:
  - {object: toner, person: frank, priority: 6}
  - {object: folder, person: erin, priority: 2}
