# An object handed to a person, at a sim time.
string object_id
string person_id
builtin_interfaces/Time stamp
