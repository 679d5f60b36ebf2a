name: tiny_hf
world: navifloor
robot:
  drive: mecanum
  start: [0.5, 0.5, 0]
path:
  lawnmower: {min: [0.5, 0.5], max: [2, 2], spacing: 0.5}
hf_reader:
  preset: kts_srr1356
  parameters: {}
  antenna: {frame: rfid_antenna_floor, xyz: [0, 0, 0.015], rpy: [0, 1.5708, 0]}
