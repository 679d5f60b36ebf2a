# The L-CAS Alfie "long" run driven along its own recorded route (AMCL poses of the run) past its own
# tags with the ThingMagic M6e preset fitted to it: the simulated counterpart of the real recording for
# read_statistics --compare (README "Calibration"). Needs ../shared/data/real/ next to the repository.
# Written by hand (not by make_worlds.py).
name: lcas_alfie_long
description: "L-CAS Alfie long run (698 s): the recorded AMCL route, thingmagic_m6e, one forward antenna"
source: "../shared/data/real/lcas_alfie_long/poses.csv"
world: lcas_alfie
robot:
  drive: differential
  odom_rate: 50
path:
  pose_log: ../../../../shared/data/real/lcas_alfie_long/poses.csv
uhf_reader:
  preset: thingmagic_m6e
  antennas:
    # Mount not documented: one antenna at base_link looking forward (reads mostly within +-60 deg of the
    # heading, data README), z = 0 like the tags (2-D setup). The same mount import_csv is given.
    - {frame: rfid_antenna, xyz: [0, 0, 0], rpy: [0, 0, 0]}
