frame: map
tags: [
  {epc: "E2001", position: [1, 2, 0.5], covariance: [0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.01], detections: 40, moves: 2}
  ]
