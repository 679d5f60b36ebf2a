frame: map
grid: {origin: [0.125, 0.125], pitch: 0.25, rows: 2, columns: 3, uid_prefix: "E0040150000", uid_first: 1, uid_digits: 5}
