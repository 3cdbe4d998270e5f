# Three deliveries in the default office. Entities not listed in initial_regions start in a region
# drawn from their prior with this seed.
office: default
seed: 11
# The office has more objects (for bench/delivery.py); this scenario keeps these.
objects: [mug, stapler, book, laptop, parcel]
initial_regions:
  alice: lab_desk
  carol: office_b_desk
tasks:
  - {object: mug, person: alice, priority: 8}
  - {object: stapler, person: carol, priority: 3}
  - {object: book, person: bob, priority: 5}
