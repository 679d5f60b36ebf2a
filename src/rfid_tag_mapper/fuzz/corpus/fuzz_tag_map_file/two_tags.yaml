frame: map
tags:
  - epc: "E20000112233"
    position: [1.25, -3.5, 0.75]
    covariance: [0.04, 0.001, 0, 0.001, 0.09, 0, 0, 0, 0.25]
    detections: 17
  - epc: "0A0B"
    position: [100, 2e-05, 2]
    covariance: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    detections: 3
