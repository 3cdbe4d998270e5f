# A region (thesis 7.2): a place inside one room where people or objects are found, modelled as a
# 2-D Gaussian in the map frame.
string name
string room
# Mean position in the map frame, metres.
float64 mean_x
float64 mean_y
# Covariance, row-major 2x2 [xx, xy, yx, yy], m^2.
float64[4] covariance
