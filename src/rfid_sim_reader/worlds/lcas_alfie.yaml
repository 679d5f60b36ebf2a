# L-CAS robot Alfie, "long" run (University of Lincoln, 2016-08-31): the tags the experimenters configured
# (../shared/data/real/lcas_alfie_long/truth.yaml, static tf map -> rfid/tags/<EPC> of their launch file),
# in the run's AMCL map frame. Heights are not documented (2-D setup): z = 0, like the antenna mount the
# scenario assumes. Dipole axes vertical (assumed: tags on upright surfaces; in a 2-D setup then every
# line of sight is broadside). Tags ...07 and ...11 are left out of the simulated world: in 698 s they
# were never read although within 3 m in front of the antenna for 19 % and 5 % of the poses (dead,
# shielded or placed elsewhere: the recording cannot tell which), so simulating them would add reads the
# real reader never made. Written by hand from truth.yaml (not by make_worlds.py).
frame: map
name: lcas_alfie
description: "L-CAS Alfie long run: the 2 tags read (of 4 configured), positions from the experimenters' launch file"
source: "LCAS/RFID@60dd76d pr_model/launch/1_replay_long_model.launch via ../shared/data/real/lcas_alfie_long/truth.yaml"
bounds: {min: [-1, -0.5], max: [5, 6]}
tags:
  - {epc: "300833B2DDD9014000000009", position: [1.480, 5.280, 0.000], axis: [0, 0, 1], mounting_loss_db: 12}
  - {epc: "300833B2DDD9014000000014", position: [-0.340, 1.630, 0.000], axis: [0, 0, 1], mounting_loss_db: 7}
