format: rfid_sensor_model/fingerprint_model
version: 1
k_max: 3
distance_step: 0.5
distance_bins: 10000000
table: [[0.2, 0.5, 0.9]]
