# The estimated position of one tag.

# Tag identifier (upper-case hex EPC or UID).
string epc

# Estimated position in the map frame of the enclosing TagMap, metres (weighted particle mean).
geometry_msgs/Point position

# Position covariance, m^2, 3x3 row-major (x, y, z).
float64[9] covariance

# Number of detections of the tag integrated so far (all antennas).
uint32 detections

# Number of particles currently representing the tag (0 when kept as a compact Gaussian).
uint32 particles

# True once the covariance has fallen below the mapper's convergence threshold.
bool converged

# True once the tag's reads stopped fitting its estimate (it was moved) and it was re-mapped from scratch.
bool moved

# Stamps (s, the clock of the inventories) of the tag's first and last detection; -1 when unknown (a tag
# resumed from a map file written before they were kept).
float64 first_seen
float64 last_seen
