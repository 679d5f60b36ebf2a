# Defaults of rfid_sim_reader (generate_dataset --print-presets > config/presets.yaml).
# Scenario files override any of these by name (uhf_reader.parameters, hf_reader.parameters,
# robot.follower, robot.odometry, amcl). Values: default   # [min, max] unit, source.
uhf_reader_presets:
  impinj_speedway_r1000:
    ports: 4   # [1, 64] antenna ports (Speedway R1000: 4, ALR-8780: 4)
    tx_power_dbm: 30   # [0, 33] dBm conducted at the port; R1000 max 30 dBm, ALR-8780 2 W EIRP
    cable_loss_db: 1   # [0, 10] dB, coax to the antenna, typical 1 dB
    antenna_gain_dbi: 6   # [-10, 15] dBi (dBic) peak gain of the circular patch
    azimuth_beamwidth_deg: 70   # [10, 180] deg, -3 dB beamwidth in the antenna's x/y plane
    elevation_beamwidth_deg: 70   # [10, 180] deg, -3 dB beamwidth in the x/z plane
    front_to_back_db: 20   # [0, 40] dB, 3GPP A_m: back-lobe attenuation
    polarization_loss_db: 3   # [0, 10] dB, circular reader antenna to linear tag: 3 dB
    tag_gain_dbi: 2.15   # [-10, 5] dBi, half-wave dipole peak 2.15 dBi
    tag_pattern_floor_db: -15   # [-40, 0] dB, depth of the dipole null (real tags fill it)
    tag_sensitivity_dbm: -17   # [-30, 0] dBm, chip power-up threshold (Alien Higgs-3 -18)
    mounting_loss_mean_db: 3   # [0, 30] dB, detuning by the surface, per tag
    mounting_loss_sigma_db: 1.5   # [0, 10] dB, tag-to-tag spread of the mounting loss
    backside_loss_db: 10   # [0, 40] dB, antenna behind the surface the tag is stuck to
    backscatter_loss_db: 10   # [0, 30] dB, modulation efficiency of the tag's backscatter
    reader_sensitivity_dbm: -80   # [-100, -40] dBm, weakest reply the reader decodes
    reports_rssi: 1   # [0, 1] 1: reader reports RSS in dBm, 0: NaN
    rssi_min_dbm: -80   # [-120, 0] dBm, lowest reported RSS (Liu: -80)
    rssi_max_dbm: -35   # [-120, 0] dBm, RSS saturates here (Liu: -35)
    rssi_step_db: 1   # [0, 10] dB, RSS quantization step (0: none)
    rssi_noise_db: 0.5   # [0, 10] dB, receiver measurement noise per read
    reports_phase: 1   # [0, 1] 1: reader reports backscatter phase, 0: NaN
    phase_noise_rad: 0.1   # [0, 3] rad, phase noise per read
    shadowing_sigma_db: 4   # [0, 20] dB, indoor shadowing 3..6 dB
    shadowing_correlation_m: 0.5   # [0.01, 20] m, correlation length of the field
    fading_sigma_db: 2   # [0, 20] dB, fast fading per read (channel hopping, people)
    min_distance_m: 0.15   # [0.01, 1] m, Friis is clamped below (near field)
    breakpoint_m: 4   # [0.1, 100] m, two-slope model: free space (Friis) up to here
    path_loss_exponent_far: 3   # [1.5, 6] beyond the breakpoint (indoor clutter, 2.5..3.5); 3 reproduces 'range up to 8 m' (Liu) / 7 m (Vorst)
    dwell_time_s: 0.25   # [0.001, 10] s, time the reader spends on one antenna per round
    antenna_switch_s: 0.01   # [0, 1] s, antenna multiplexer switching time
    round_overhead_s: 0.02   # [0, 2] s, report generation and host transfer per round
    timing_jitter_s: 0.005   # [0, 1] s, uniform jitter of each dwell
    per_tag_time_s: 0.004   # [0.0001, 1] s, Gen2 singulation time per tag: dwell capacity
    miss_probability: 0.02   # [0, 1] probability a powered tag's reply is lost
    miss_per_tag: 0.002   # [0, 1] extra miss probability per other tag in the field (collisions)
    miss_max: 0.5   # [0, 1] upper limit of the miss probability
    ghost_rate: 0.01   # [0, 10] expected ghost reads (far tags via reflections) per dwell
    channels_hz: [8.657e+08, 8.663e+08, 8.669e+08, 8.675e+08]   # ETSI EN 302 208 channels (Tübingen)
  alien_alr8780:
    ports: 4   # [1, 64] antenna ports (Speedway R1000: 4, ALR-8780: 4)
    tx_power_dbm: 28   # [0, 33] dBm conducted at the port; R1000 max 30 dBm, ALR-8780 2 W EIRP
    cable_loss_db: 1   # [0, 10] dB, coax to the antenna, typical 1 dB
    antenna_gain_dbi: 6   # [-10, 15] dBi (dBic) peak gain of the circular patch
    azimuth_beamwidth_deg: 70   # [10, 180] deg, -3 dB beamwidth in the antenna's x/y plane
    elevation_beamwidth_deg: 70   # [10, 180] deg, -3 dB beamwidth in the x/z plane
    front_to_back_db: 20   # [0, 40] dB, 3GPP A_m: back-lobe attenuation
    polarization_loss_db: 3   # [0, 10] dB, circular reader antenna to linear tag: 3 dB
    tag_gain_dbi: 2.15   # [-10, 5] dBi, half-wave dipole peak 2.15 dBi
    tag_pattern_floor_db: -15   # [-40, 0] dB, depth of the dipole null (real tags fill it)
    tag_sensitivity_dbm: -15   # [-30, 0] dBm, chip power-up threshold (Alien Higgs-3 -18)
    mounting_loss_mean_db: 3   # [0, 30] dB, detuning by the surface, per tag
    mounting_loss_sigma_db: 1.5   # [0, 10] dB, tag-to-tag spread of the mounting loss
    backside_loss_db: 10   # [0, 40] dB, antenna behind the surface the tag is stuck to
    backscatter_loss_db: 10   # [0, 30] dB, modulation efficiency of the tag's backscatter
    reader_sensitivity_dbm: -80   # [-100, -40] dBm, weakest reply the reader decodes
    reports_rssi: 0   # [0, 1] 1: reader reports RSS in dBm, 0: NaN
    rssi_min_dbm: -80   # [-120, 0] dBm, lowest reported RSS (Liu: -80)
    rssi_max_dbm: -35   # [-120, 0] dBm, RSS saturates here (Liu: -35)
    rssi_step_db: 1   # [0, 10] dB, RSS quantization step (0: none)
    rssi_noise_db: 0.5   # [0, 10] dB, receiver measurement noise per read
    reports_phase: 0   # [0, 1] 1: reader reports backscatter phase, 0: NaN
    phase_noise_rad: 0.1   # [0, 3] rad, phase noise per read
    shadowing_sigma_db: 4   # [0, 20] dB, indoor shadowing 3..6 dB
    shadowing_correlation_m: 0.5   # [0.01, 20] m, correlation length of the field
    fading_sigma_db: 2   # [0, 20] dB, fast fading per read (channel hopping, people)
    min_distance_m: 0.15   # [0.01, 1] m, Friis is clamped below (near field)
    breakpoint_m: 4   # [0.1, 100] m, two-slope model: free space (Friis) up to here
    path_loss_exponent_far: 3   # [1.5, 6] beyond the breakpoint (indoor clutter, 2.5..3.5); 3 reproduces 'range up to 8 m' (Liu) / 7 m (Vorst)
    dwell_time_s: 0.15   # [0.001, 10] s, time the reader spends on one antenna per round
    antenna_switch_s: 0.02   # [0, 1] s, antenna multiplexer switching time
    round_overhead_s: 0.02   # [0, 2] s, report generation and host transfer per round
    timing_jitter_s: 0.005   # [0, 1] s, uniform jitter of each dwell
    per_tag_time_s: 0.005   # [0.0001, 1] s, Gen2 singulation time per tag: dwell capacity
    miss_probability: 0.02   # [0, 1] probability a powered tag's reply is lost
    miss_per_tag: 0.002   # [0, 1] extra miss probability per other tag in the field (collisions)
    miss_max: 0.5   # [0, 1] upper limit of the miss probability
    ghost_rate: 0.01   # [0, 10] expected ghost reads (far tags via reflections) per dwell
    channels_hz: [8.657e+08, 8.663e+08, 8.669e+08, 8.675e+08]   # ETSI EN 302 208 channels (Tübingen)
hf_reader_presets:
  kts_srr1356:
    radius_m: 0.1   # [0.001, 1] m, detection circle radius; Heß & Röhrig: 0.100 at 15 mm height
    poll_period_s: 0.03   # [0.001, 10] s, reader poll period
    latency_s: 0.01   # [0, 1] s, mean delay sample -> host
    latency_jitter_s: 0.005   # [0, 1] s, uniform +- jitter of the delay
    detection_probability: 0.99   # [0, 1] probability of a read inside the area
    placement_sigma_m: 0.003   # [0, 0.1] m, tag placement noise per axis
follower:
  max_speed: 0.2   # [0.01, 5] m/s
  max_yaw_rate: 0.5   # [0.01, 10] rad/s
  max_accel: 0.5   # [0.01, 10] m/s^2
  max_yaw_accel: 1   # [0.01, 20] rad/s^2
  waypoint_tolerance: 0.05   # [0.001, 2] m
  turn_in_place_above: 0.4   # [0.01, 3.2] rad
  yaw_gain: 1.5   # [0.01, 20] 1/s
  holonomic: 0   # [0, 1] 1: Mecanum
  heading: 0   # [-7, 7] rad, heading held by a holonomic robot
  repeat: 0   # [0, 1] 1: repeat the path
differential_odometry:
  distance_sigma: 0.01   # [0, 1] m/sqrt(m), random distance error
  heading_per_distance: 0.01   # [0, 1] rad/sqrt(m), random heading error per distance
  heading_per_turn: 0.05   # [0, 1] rad/sqrt(rad), random heading error per turn
  distance_scale_sigma: 0.005   # [0, 0.5] fraction, systematic distance scale (per run)
  rotation_scale_sigma: 0.01   # [0, 0.5] fraction, systematic rotation scale (per run)
  curvature_bias_sigma: 0.002   # [0, 0.5] rad/m, systematic curvature (per run)
mecanum_odometry:
  alpha_x_x: 0.05   # [0, 2] Heß & Röhrig Eq. 5: sigma_x per |delta x|
  alpha_x_y: 0.01   # [0, 2] Heß & Röhrig Eq. 5: sigma_x per |delta y|
  alpha_x_theta: 0.01   # [0, 2] Heß & Röhrig Eq. 5: sigma_x per |delta theta|
  alpha_x_phi: 0.005   # [0, 2] Heß & Röhrig Eq. 5: sigma_x per |delta phi|
  alpha_y_x: 0.01   # [0, 2] Heß & Röhrig Eq. 5: sigma_y per |delta x|
  alpha_y_y: 0.08   # [0, 2] Heß & Röhrig Eq. 5: sigma_y per |delta y|
  alpha_y_theta: 0.01   # [0, 2] Heß & Röhrig Eq. 5: sigma_y per |delta theta|
  alpha_y_phi: 0.005   # [0, 2] Heß & Röhrig Eq. 5: sigma_y per |delta phi|
  alpha_theta_x: 0.01   # [0, 2] Heß & Röhrig Eq. 5: sigma_theta per |delta x|
  alpha_theta_y: 0.02   # [0, 2] Heß & Röhrig Eq. 5: sigma_theta per |delta y|
  alpha_theta_theta: 0.05   # [0, 2] Heß & Röhrig Eq. 5: sigma_theta per |delta theta|
  alpha_theta_phi: 0.002   # [0, 2] Heß & Röhrig Eq. 5: sigma_theta per |delta phi|
  coupling_per_distance: 0.2   # [0, 10] rad/m, std of the coupling error increment
  scale_x_sigma: 0.01   # [0, 0.5] fraction, systematic x scale (per run)
  scale_y_sigma: 0.03   # [0, 0.5] fraction, systematic y scale (per run)
  scale_yaw_sigma: 0.02   # [0, 0.5] fraction, systematic yaw scale (per run)
amcl:
  sigma_xy: 0.05   # [0, 5] m, std of the position error
  sigma_yaw: 0.02   # [0, 1] rad, std of the heading error
  correlation_distance: 2   # [0.01, 1000] m travelled to decorrelate
  radians_to_metres: 0.5   # [0, 10] m per rad of rotation
  update_min_d: 0.2   # [0, 10] m, amcl update_min_d
  update_min_a: 0.5236   # [0, 6.3] rad, amcl update_min_a
  tf_rate: 10   # [0.1, 100] Hz, map->odom publication rate
