# Duke hospirfidbot "Test 1" driven along its own recorded odometry (15 s standstill, then 7.7 m down the
# hallway) past its own 5 tags with the thingmagic_m5e preset: the simulated counterpart of the real
# recording for read_statistics --compare. The tags' truth is in the odometry frame, so the AMCL stand-in
# is exact (sigma 0): map -> base_link is the recorded odometry, as in the imported real bag.
# Needs ../shared/data/real/ next to the repository. Written by hand (not by make_worlds.py).
name: duke_hallway_test1
description: "Duke hospirfidbot Test 1 (36 s): recorded odometry route, thingmagic_m5e, one antenna facing the right wall"
source: "../shared/data/real/duke_hallway_test1/poses.csv"
world: duke_hallway
robot:
  drive: differential
  odom_rate: 50
path:
  pose_log: ../../../../shared/data/real/duke_hallway_test1/poses.csv
amcl: {enabled: true, sigma_xy: 0, sigma_yaw: 0}
uhf_reader:
  preset: thingmagic_m5e
  antennas:
    # Mount not documented: facing the right wall (the tags are read as far ahead as behind, symmetric
    # about their slots: a side-looking antenna), z = 0 like the tags.
    - {frame: rfid_antenna, xyz: [0, 0, 0], rpy: [0, 0, -1.5708]}
