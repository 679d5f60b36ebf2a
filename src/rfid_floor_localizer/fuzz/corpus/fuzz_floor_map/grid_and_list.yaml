grid:
  origin: [0, 0]
  pitch: 0.5
  rows: 2
  columns: 2
  uid_prefix: "AB"
tags:
  - {epc: "CD01", position: [3.0, 3.0]}
