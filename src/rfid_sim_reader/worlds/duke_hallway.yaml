# Duke hospirfidbot "Test 1" (2009-07-24): 5 tags 4 ft (1.2192 m) apart along the right hallway wall, in
# the run's odometry frame (../shared/data/real/duke_hallway_test1/truth.yaml: derived, not surveyed: the
# along-track offset was fitted to the RSSI peaks, the wall from the laser; height unknown -> z = 0).
# Dipole axes vertical, surface normal facing the hallway (+y): assumed, tags stuck on the wall.
# Written by hand from truth.yaml (not by make_worlds.py).
frame: map
name: duke_hallway
description: "Duke hospirfidbot Test 1: 5 tags along the right wall of a hallway (derived truth)"
source: "yakub77/hospirfidbot logs/ via ../shared/data/real/duke_hallway_test1/truth.yaml"
bounds: {min: [-1, -1], max: [9, 1.3]}
tags:
  - {epc: "00000000000000000E001144", position: [0.306, -0.872, 0.000], normal: [0, 1, 0], axis: [0, 0, 1]}
  - {epc: "00000000000000000E001170", position: [1.525, -0.834, 0.000], normal: [0, 1, 0], axis: [0, 0, 1]}
  - {epc: "00000000000000000F001141", position: [2.744, -0.826, 0.000], normal: [0, 1, 0], axis: [0, 0, 1]}
  - {epc: "00000000000000000E001150", position: [3.963, -0.843, 0.000], normal: [0, 1, 0], axis: [0, 0, 1]}
  - {epc: "00000000000000000F00114D", position: [5.182, -0.913, 0.000], normal: [0, 1, 0], axis: [0, 0, 1]}
