# Floor map of the simulator's `navifloor` world (rfid_sim_reader/worlds/navifloor.yaml) as a grid
# definition: 40 x 25 tags at 250 mm, UIDs E004015000000001 ... E0040150000003E8 row by row.
frame: map
grid:
  origin: [0.125, 0.125]
  pitch: 0.25
  rows: 25
  columns: 40
  uid_prefix: "E0040150000"
  uid_first: 1
  uid_digits: 5
