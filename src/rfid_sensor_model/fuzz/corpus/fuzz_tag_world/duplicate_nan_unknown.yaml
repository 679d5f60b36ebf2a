frame: map
tags:
  - {epc: AA, position: [1, 2, 3]}
  - {epc: aa, position: [1, .nan, 3]}
tag: []
