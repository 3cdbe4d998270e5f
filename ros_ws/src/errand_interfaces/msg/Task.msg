# A delivery task: bring object_id to person_id.
uint8 STATUS_PENDING=0
uint8 STATUS_ACTIVE=1
uint8 STATUS_PICKED_UP=2
uint8 STATUS_DELIVERED=3
uint8 STATUS_CANCELLED=4
uint8 STATUS_FAILED=5
uint32 id
string object_id
string person_id
# Reward for completing the task (larger = more important), > 0.
float64 priority
uint8 status
# Sim times: accepted, picked up, finished (zero when not yet).
builtin_interfaces/Time created
builtin_interfaces/Time picked_up
builtin_interfaces/Time finished
# Why it failed (FAILED), or how a task that ended while its object was carried left it (where
# the object was put down); empty otherwise.
string reason
