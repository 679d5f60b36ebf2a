frame: map
tags:
  - {epc: "0A", position: [0, 0, 0]}
  - {epc: "0a", position: [1, 0, 0]}
