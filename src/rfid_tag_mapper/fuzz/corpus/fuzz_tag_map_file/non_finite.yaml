frame: map
tags:
  - {epc: "AB", position: [.nan, 0, 1], covariance: [1, 0, 0, 0, 1, 0, 0, 0, .inf], detections: 1}
