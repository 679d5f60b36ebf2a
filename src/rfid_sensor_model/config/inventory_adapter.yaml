# Defaults of inventory_adapter (private parameters). A value outside its range stops the node at start-up
# with a message naming the parameter and the range.
input_topic: /rfid/rfid_detect   # std_msgs/String, one read per message (non-empty)
output_topic: /rfid/inventory    # rfid_msgs/Inventory, one message per round (non-empty)
format: mercury                  # "<f>:<EPC>:<RSSI dBm>:<phase deg>:<freq kHz>:<tsHigh>:<tsLow>" (the only one)
window: 0.5                      # s, length of a round, in [0.001, 3600]
base_frame: base_link            # header.frame_id of the rounds (non-empty)
reader: thingmagic_mercury       # Inventory.reader and the diagnostics hardware id (non-empty)
antenna_frames: [rfid_antenna]   # one: every read is its; several: indexed by the string's first field; no duplicates
emit_empty_rounds: false         # publish rounds without reads (negative information) only if the reader reads continuously
max_empty_rounds: 1000           # cap of empty rounds after a pause, in [0, 1e6]
min_rssi: -150.0                 # dBm, in [-300, 100]: reads below are dropped (bad_rssi)
max_rssi: 30.0                   # dBm, in [-300, 100], > min_rssi: reads above are dropped (bad_rssi)
check_reader_clock: true         # compare each read's reader clock with its arrival (read_from_past / _future)
max_clock_skew: 5.0              # s, in [0.001, 1e6]: allowed change of (arrival - reader clock) from the usual
clock_reanchor_reads: 20         # in [1, 1e6]: this many reads agreeing on a new clock offset re-anchor it (reader reboot)
time_jump_tolerance: 1.0         # s, in [0, 3600]: ROS time going back by more restarts the rounds (bag loop)
max_reads_before_clock: 1000     # in [0, 1e6]: reads arriving before the first /clock are held (then stamped with the first valid time); beyond this many, no_clock drops
diagnostics_period: 1.0          # s, in [0.1, 60]: /diagnostics publication period (wall clock)
