# A door: the gap in the walls between two rooms, as a segment in the map frame, metres.
string name
string room_a
string room_b
float64 x0
float64 y0
float64 x1
float64 y1
