# One read of one tag by one antenna.

# Tag identifier as upper-case hex without separators: the EPC for UHF tags, the UID for HF tags.
string epc

# tf frame id of the antenna that saw the tag (one frame per antenna, e.g. "rfid_antenna_top").
string antenna

# Received signal strength in dBm as reported by the reader. NaN if the reader gives none (HF readers).
float32 rssi

# Backscatter phase in radians, in [0, 2*pi). NaN if the reader gives none.
float32 phase

# Carrier frequency of the read in Hz. 0 if unknown.
float64 frequency

# Time of the read (reader clock mapped to ROS time). Zero means "use the inventory's header stamp".
time stamp
