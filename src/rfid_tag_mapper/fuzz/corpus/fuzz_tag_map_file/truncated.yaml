frame: map
tags:
  - epc: "E2000011"
    position: [1.25, -3.5, 0.