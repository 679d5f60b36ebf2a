# A hand-made 3D combined model of 2 x 2 x 2 cells of 0.5 m for the antenna_model_view rostest.
format: rfid_sensor_model/antenna_model
version: 1
dims: 3
type: combined
floor_probability: 0.001
grid: {min_corner: [0, -0.5, -0.5], cell_size: [0.5, 0.5, 0.5], cells: [2, 2, 2]}
info: {source: hand-made, created: "2026-12-13", antennas: rfid_antenna_top, smoothing: none, observations: 0}
p_detect: [0.9, 0.5, 0.02, 0.3, 0.0, 0.8, 0.04, 1.0]
rss_mean: [-45, -55, -70, -60, -75, -50, -72, -40]
rss_std: [2, 2, 2, 2, 2, 2, 2, 2]
