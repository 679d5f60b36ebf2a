frame: map
tags:
  - {epc: "0A", position: [0, .nan, 0]}
[a]: 1
