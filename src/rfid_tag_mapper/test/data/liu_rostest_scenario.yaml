# Scenario of the rfid_tag_mapper rostest (derived from liu_b110; regenerate test data with scripts/make_test_data.sh).
name: liu_rostest
description: "rfid_tag_mapper rostest: 300 inventories (~160 s) along the south half of the Liu lab, b = 1.1 m"
world: liu_lab
min_inventories: 300
max_duration: 200
robot:
  drive: differential
  odom_rate: 50
  start: [1.3, 1.4, 0]
  follower: {max_speed: 0.2, max_yaw_rate: 0.5}   # Liu: robot steered at <= 0.2 m/s
  odometry:   # Scitos G5 (chosen, typical differential drive): see README "Odometry"
    distance_sigma: 0.01
    heading_per_distance: 0.01
    heading_per_turn: 0.05
    distance_scale_sigma: 0.005
    rotation_scale_sigma: 0.01
    curvature_bias_sigma: 0.002
path:
  repeat: true
  waypoints:
    - [1.3, 1.4]
    - [8.8, 1.4]
    - [8.8, 4.6]
    - [1.3, 4.6]
    - [1.3, 1.4]
    - [2, 2]
    - [2, 4]
    - [8.2, 4]
    - [8.2, 2]
    - [2, 2]
    - [3, 1.6]
    - [3, 3]
    - [3, 4.4]
    - [7, 4.4]
    - [7, 3]
    - [7, 1.6]
    - [3, 1.6]
    - [1, 1.2]
    - [1, 4.8]
    - [9, 4.8]
    - [9, 1.2]
    - [1, 1.2]
amcl: {sigma_xy: 0.05, sigma_yaw: 0.02}   # laser MCL ground truth of Liu (chosen magnitude)
uhf_reader:
  preset: impinj_speedway_r1000   # Liu: Impinj Speedway R1000, RSS -35..-80 dBm, range <= 8 m
  parameters:
    dwell_time_s: 0.25            # chosen: 2 antennas -> ~0.54 s per round (>= 2000 rounds per ~20 min log)
  antennas:
    - {frame: rfid_antenna_bottom, xyz: [0.1, 0.25, 0.35], rpy: [0, 0, 1.5708]}
    - {frame: rfid_antenna_top, xyz: [0.1, 0.25, 1.45], rpy: [0, 0, 1.5708]}
