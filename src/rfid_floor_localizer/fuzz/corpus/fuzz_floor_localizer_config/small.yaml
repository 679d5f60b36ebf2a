estimators: "qekf, qefir"
primary: qekf
seed: 7
detection_polygon: [[0.1, 0.1], [-0.1, 0.1], [-0.1, -0.1], [0.1, -0.1]]
motion_sigma_min: [1.0e-5, 1.0e-5, 1.0e-5]
reorder_delay: 0.05
time_jump_tolerance: 2.0
publish_tf: false
