# An object handed to a person, at a sim time.
string object_id
string person_id
builtin_interfaces/Time stamp
# When the person left it back in the office (a RETURNED event); zero while they have it.
builtin_interfaces/Time returned
