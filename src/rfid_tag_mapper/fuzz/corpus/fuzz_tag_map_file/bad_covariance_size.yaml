frame: map
tags:
  - {epc: "AB", position: [0, 0, 1], covariance: [1, 0, 0, 1, 0, 1], detections: 1}
