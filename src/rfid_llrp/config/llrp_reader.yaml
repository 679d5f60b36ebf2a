# Defaults of llrp_reader (private parameters). A value outside its range stops the node at start-up with a
# message naming the parameter and the range.
host: ""                         # REQUIRED: the reader's host name or IP address
port: 5084                       # TCP port, in [1, 65535] (5084: LLRP, IANA)
antenna_ports: [1]               # reader antenna ports queried in every round, in this order, in [1, 65535], no duplicates
antenna_frames: [rfid_antenna]   # tf frame of each port (same length as antenna_ports, non-empty, no duplicates)
tx_power: 0.0                    # dBm at the port, in [0, 40]: the nearest entry of the reader's power table; 0 = its highest
round_duration: 0.5              # s, in [0.01, 60]: one AISpec over all antenna_ports = one round
session: 1                       # Gen2 session, in [-1, 3]; -1 = the reader's default
tag_population: 32               # expected tags in the field, in [1, 65535] (C1G2SingulationControl)
impinj_extensions: auto          # auto (if the reader's manufacturer is Impinj, 25882), on, off: phase, peak RSSI in dBm x 100
impinj_search_mode: 2            # ImpinjInventorySearchMode, in [0, 3]: 0 reader selected, 1 single target, 2 dual target, 3 single target with suppression
reset_to_factory_default: true   # SET_READER_CONFIG resets the reader first (no leftover ROSpecs / settings)
keepalive: 5.0                   # s, in [0, 3600]: reader KEEPALIVE period; 0 = off; silence for 3 periods = lost connection
connect_timeout: 5.0             # s, in [0.1, 600]
response_timeout: 5.0            # s, in [0.1, 600]: the reader must answer each request within this
reconnect_min: 0.5               # s, in [0.01, 600]: first wait after a lost connection; doubles up to reconnect_max
reconnect_max: 8.0               # s, in [reconnect_min, 3600]
round_grace: 0.3                 # s, in [0, 60]: a round without reads waits this long for a late report
clock: offset                    # offset: ROS time = reader time + the usual (arrival - reader time); reader: the reader's UTC clock is the ROS clock (NTP, or the simulator)
max_clock_skew: 5.0              # s, in [0.001, 1e6]: rounds whose (arrival - reader time) leaves the usual by more are dropped
clock_reanchor_rounds: 20        # in [1, 1e6]: this many rounds agreeing on a new offset re-anchor it (reader reboot, clock set)
rospec_id: 1                     # in [1, 2147483647]: the ROSpec this driver adds and deletes
base_frame: base_link            # header.frame_id of the rounds (non-empty)
reader: llrp_reader              # Inventory.reader and the diagnostics hardware id (non-empty)
output_topic: /rfid/inventory    # rfid_msgs/Inventory, one message per round (non-empty)
diagnostics_period: 1.0          # s, in [0.1, 60]: /diagnostics publication period (wall clock)
