# Defaults of inventory_adapter (private parameters).
input_topic: /rfid/rfid_detect   # std_msgs/String, one read per message
output_topic: /rfid/inventory    # rfid_msgs/Inventory, one message per round
format: mercury                  # "<f>:<EPC>:<RSSI dBm>:<phase deg>:<freq kHz>:<tsHigh>:<tsLow>"
window: 0.5                      # s, length of a round, in [0.001, 3600]
base_frame: base_link            # header.frame_id of the rounds
reader: thingmagic_mercury       # Inventory.reader
antenna_frames: [rfid_antenna]   # one: every read is its; several: indexed by the string's first field
emit_empty_rounds: false         # publish rounds without reads (negative information) only if the reader reads continuously
max_empty_rounds: 1000           # cap of empty rounds after a pause, in [0, 1e6]
