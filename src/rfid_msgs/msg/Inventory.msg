# One inventory round of one reader: every antenna in `antennas` was queried during the round, and
# `reads` holds every read of the round. An antenna that was queried and did not report a tag is a
# non-detection of that tag; this is why the round, not the single read, is the unit of exchange.

# stamp: end of the round. frame_id: the robot's base frame (e.g. "base_link").
std_msgs/Header header

# Reader id or model, e.g. "impinj_speedway_r1000", "alien_alr8780", "kts_srr1356".
string reader

# tf frame ids of the antennas queried in this round, in query order.
string[] antennas

# All reads of the round, in the order the reader reported them. May be empty.
TagRead[] reads

# Transmit power in dBm (conducted, at the antenna port). NaN if unknown.
float32 tx_power
