# A wall as a straight segment in the map frame (REP-103: x forward/east, y left/north), metres.
float64 x0
float64 y0
float64 x1
float64 y1
