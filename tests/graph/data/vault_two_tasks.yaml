# The key (out of reach, in the vault) and the pen, both for alice.
office: vault
seed: 3
initial_regions:
  key: safe
  pen: hall
tasks:
  - {object: key, person: alice, priority: 9}
  - {object: pen, person: alice, priority: 1}
