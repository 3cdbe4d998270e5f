# One detection of an entity by the depth camera (thesis 7.3), map frame.
string entity_id
uint16 label
# Measured position, metres.
float64 x
float64 y
# Measurement error covariance, row-major 2x2, m^2: a Gaussian whose axes lie along and across the
# ray from the sensor.
float64[4] covariance
# Range and bearing of the measurement from the sensor (bearing in the map frame), m and rad.
float64 range_m
float64 bearing_rad
