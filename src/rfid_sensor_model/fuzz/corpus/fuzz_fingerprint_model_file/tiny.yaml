format: rfid_sensor_model/fingerprint_model
version: 1
k_max: 2
distance_step: 0.5
distance_bins: 3
info: {source: "hand-made", created: "2026-12-13", pairs: 10, bandwidth: 0.2}
table: [[0.2, 0.5, 0.9], [0.3, 0.3, 0.05], [0.5, 0.2, 0.05]]
prior: [0.5, 0.3, 0.2]
