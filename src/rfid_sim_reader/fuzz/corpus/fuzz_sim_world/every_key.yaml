name: tiny
description: "every key of the schema"
source: hand-made
frame: map
bounds: {min: [0, 0], max: [4, 3]}
obstacles:
  - {name: wall, min: [1, 0, 0], max: [1.2, 3, 2.5], attenuation_db: 10}
tags:
  - {epc: "E2000001", position: [0.5, 0.5, 1.0], normal: [1, 0, 0], axis: [0, 0, 1], mounting_loss_db: 3}
  - {epc: "e2000002", position: [3.5, 2.5, 0.2]}
