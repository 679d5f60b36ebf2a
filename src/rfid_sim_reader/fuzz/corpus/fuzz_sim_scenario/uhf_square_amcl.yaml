name: tiny_uhf
world: liu_lab
start_time: 100.0
max_duration: 60
min_inventories: 10
environment_seed: 2
robot:
  drive: differential
  odom_rate: 50
  start: [0, 0, 0]
  follower: {max_speed: 0.2}
  odometry: {distance_sigma: 0.01}
path:
  square: {origin: [0, 0], side: 2, angle_deg: 5, clockwise: false, laps: 2}
  repeat: true
amcl: {enabled: true, sigma_xy: 0.05}
uhf_reader:
  preset: impinj_speedway_r1000
  parameters: {dwell_time_s: 0.25, channels_hz: [865.7e6, 866.3e6]}
  antennas:
    - {frame: rfid_antenna_bottom, xyz: [0, 0.2, 0.35], rpy: [0, 0, 1.5708]}
    - {frame: rfid_antenna_top, xyz: [0, 0.2, 1.45], rpy: [0, 0, 1.5708]}
