frame: map
name: tiny
bounds: {min: [0, 0], max: [1, 1]}
tags:
  - {epc: "E004015000000001", position: [0.125, 0.125, 0]}
  - {epc: "E004015000000002", position: [0.375, 0.125, 0], normal: [0, 0, 1]}
  - {epc: "e004015000000003", position: [0.625, 0.125]}
