# Defaults of rfid_sim_reader (generate_dataset --print-presets > config/presets.yaml).
# Scenario files override any of these by name (uhf_reader.parameters, hf_reader.parameters,
# robot.follower, robot.odometry, amcl). Values: default   # [min, max] unit, source.
uhf_reader_presets:
  impinj_speedway_r1000:
    ports: 4   # [1, 64] antenna ports (Speedway R1000: 4, ALR-8780: 4); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    tx_power_dbm: 30   # [0, 33] dBm conducted at the port; R1000 max 30 dBm, ALR-8780 2 W EIRP; source: Liu: 2 W ERP = 30 dBm + 6 dBi - 1 dB (datasheet max 30 dBm)
    cable_loss_db: 1   # [0, 10] dB, coax to the antenna, typical 1 dB; source: Liu: 2 W ERP (with 6 dBi); typical 1 dB
    antenna_gain_dbi: 6   # [-10, 15] dBi (dBic) peak gain of the circular patch; source: Liu: 2 W ERP; 6 dBic patch (datasheet class)
    azimuth_beamwidth_deg: 60   # [10, 180] deg, -3 dB beamwidth in the antenna's x/y plane; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    elevation_beamwidth_deg: 70   # [10, 180] deg, -3 dB beamwidth in the x/z plane; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    front_to_back_db: 20   # [0, 40] dB, 3GPP A_m: back-lobe attenuation; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    polarization_loss_db: 3   # [0, 10] dB, circular reader antenna to linear tag: 3 dB; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    tag_gain_dbi: 2.15   # [-10, 5] dBi, half-wave dipole peak 2.15 dBi; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    tag_pattern_floor_db: -15   # [-40, 0] dB, depth of the dipole null (real tags fill it); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    tag_sensitivity_dbm: -17   # [-30, 0] dBm, chip power-up threshold (Alien Higgs-3 -18); source: datasheet: Alien Squiggle (Higgs-3) -17..-18 dBm
    mounting_loss_mean_db: 3   # [0, 30] dB, detuning by the surface, per tag; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    mounting_loss_sigma_db: 1.5   # [0, 10] dB, tag-to-tag spread of the mounting loss; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    backside_loss_db: 10   # [0, 40] dB, antenna behind the surface the tag is stuck to; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    backscatter_loss_db: 10   # [0, 30] dB, modulation efficiency of the tag's backscatter; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    reader_sensitivity_dbm: -80   # [-100, -40] dBm, weakest reply the reader decodes; source: Liu: RSS down to -80 dBm
    reports_rssi: 1   # [0, 1] 1: reader reports RSS in dBm, 0: NaN; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    rssi_min_dbm: -80   # [-120, 0] dBm, lowest reported RSS (Liu: -80); source: Liu: RSS -35..-80 dBm
    rssi_max_dbm: -35   # [-120, 0] dBm, RSS saturates here (Liu: -35); source: Liu: RSS -35..-80 dBm
    rssi_step_db: 1   # [0, 10] dB, RSS quantization step (0: none); source: datasheet: Speedway reports integer dBm
    rssi_noise_db: 0.5   # [0, 10] dB, receiver measurement noise per read; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    reports_phase: 1   # [0, 1] 1: reader reports backscatter phase, 0: NaN; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_noise_rad: 0.24   # [0, 3] rad, sd of the Gaussian phase noise per read at phase_noise_reference_dbm of received power; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_noise_slope_rad_per_db: 0.01   # [0, 0.2] rad/dB, the sd grows by this per dB the reply is weaker than the reference (0: constant); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_noise_reference_dbm: -65   # [-120, 0] dBm, received power of phase_noise_rad; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_noise_min_rad: 0.03   # [0, 3] rad, smallest sd of the phase noise (strong replies); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_step_rad: 0.00153398   # [0, 1] rad, resolution of the reported phase (0: none); source: Impinj LLRP extension: RFPhaseAngle 12 bit, 0..4095 = 0..2 pi
    phase_multipath: 1   # [0, 1] 1: the phase is that of the direct + diffuse phasor (plane waves at the carrier), 0: of the direct path; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_multipath_share: 1   # [0, 1] share of the diffuse power (diffuse_gain_db) that adds coherently to the phase at the antenna; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    shadowing_sigma_db: 2.8   # [0, 20] dB, indoor shadowing 3..6 dB; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    shadowing_correlation_m: 0.21   # [0.01, 20] m, correlation length of the field; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    shadowing_angle_correlation_deg: 20   # [0, 360] deg, correlation of the field over the antenna's heading (0: independent of it); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    fading_sigma_db: 0.7   # [0, 20] dB, fast fading per read (channel hopping, people); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    min_distance_m: 0.15   # [0.01, 1] m, Friis is clamped below (near field); source: physics: near field below ~ lambda / 2 (the M6e's 0.6 m stands for unknown heights)
    breakpoint_m: 4   # [0.1, 100] m, two-slope model: free space (Friis) up to here; source: Liu: range up to 8 m (with exponent 3 beyond)
    path_loss_exponent_far: 3   # [1.5, 6] beyond the breakpoint (indoor clutter, 2.5..3.5); 3 reproduces 'range up to 8 m' (Liu) / 7 m (Vorst); source: Liu: range up to 8 m
    diffuse_gain_db: -39   # [-200, 0] dB, one-way gain of the diffuse multipath at 1 m, added in power to the direct path (-200: off); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    diffuse_exponent: 1.3   # [0, 6] decay of the diffuse multipath, 10 n log10(d / 1 m) dB; source: Liu: maximum read range up to 8 m: p99 read distance 8.0 m on liu_b110 seed 3 (held out; 0.4 of the M6e: 8.8 m)
    phase_range_rad: 6.28319   # [0.1, 6.2832] rad, reported phase is modulo this: 2 pi, or pi for a reader with the pi ambiguity (ThingMagic M6e); source: datasheet: Speedway reports 0..2 pi
    hop_pseudo_random: 0   # [0, 1] 1: channels in a fixed pseudo-random order, 0: table order; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    channel_dwell_s: 0   # [0, 10] s on one channel before hopping (0: a new channel every antenna dwell); source: chosen: one channel per 0.25 s antenna dwell (Liu does not state it; keeps the reproduction's reads)
    dwell_time_s: 0.25   # [0.001, 10] s, time the reader spends on one antenna per round; source: Liu: >= 2000 rounds per ~20-minute log (0.54 s per round, 2 antennas)
    antenna_switch_s: 0.01   # [0, 1] s, antenna multiplexer switching time; source: Liu: round time (chosen split)
    round_overhead_s: 0.02   # [0, 2] s, report generation and host transfer per round; source: Liu: round time (chosen split)
    timing_jitter_s: 0.005   # [0, 1] s, uniform jitter of each dwell; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    per_tag_time_s: 0.004   # [0.0001, 1] s, Gen2 singulation time per tag: dwell capacity; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    miss_probability: 0.02   # [0, 1] probability a powered tag's reply is lost; source: chosen: a 0.25 s dwell spans ~7 of the M6e's cycles, whose loss (0.2 each) does not carry over
    miss_per_tag: 0.002   # [0, 1] extra miss probability per other tag in the field (collisions); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    miss_max: 0.5   # [0, 1] upper limit of the miss probability; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    ghost_rate: 0.01   # [0, 10] expected ghost reads (far tags via reflections) per dwell; source: Liu mentions ghost reads (reflections); rate chosen
    channels_hz: [8.657e+08, 8.663e+08, 8.669e+08, 8.675e+08]   # Hz, the channels (set by hop_table unless it is custom); source: Liu: Tübingen, ETSI EN 302 208
    hop_table: etsi   # fcc | etsi (ChannelHopper.h) | custom: channels_hz as given; source: Liu: Tübingen, ETSI EN 302 208
  alien_alr8780:
    ports: 4   # [1, 64] antenna ports (Speedway R1000: 4, ALR-8780: 4); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    tx_power_dbm: 28   # [0, 33] dBm conducted at the port; R1000 max 30 dBm, ALR-8780 2 W EIRP; source: Vorst: 2 W EIRP = 28 dBm - 1 dB + 6 dBic
    cable_loss_db: 1   # [0, 10] dB, coax to the antenna, typical 1 dB; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    antenna_gain_dbi: 6   # [-10, 15] dBi (dBic) peak gain of the circular patch; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    azimuth_beamwidth_deg: 60   # [10, 180] deg, -3 dB beamwidth in the antenna's x/y plane; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    elevation_beamwidth_deg: 70   # [10, 180] deg, -3 dB beamwidth in the x/z plane; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    front_to_back_db: 20   # [0, 40] dB, 3GPP A_m: back-lobe attenuation; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    polarization_loss_db: 3   # [0, 10] dB, circular reader antenna to linear tag: 3 dB; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    tag_gain_dbi: 2.15   # [-10, 5] dBi, half-wave dipole peak 2.15 dBi; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    tag_pattern_floor_db: -15   # [-40, 0] dB, depth of the dipole null (real tags fill it); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    tag_sensitivity_dbm: -15   # [-30, 0] dBm, chip power-up threshold (Alien Higgs-3 -18); source: datasheet class of Vorst's tags (Higgs-2 generation): -15 dBm
    mounting_loss_mean_db: 3   # [0, 30] dB, detuning by the surface, per tag; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    mounting_loss_sigma_db: 1.5   # [0, 10] dB, tag-to-tag spread of the mounting loss; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    backside_loss_db: 10   # [0, 40] dB, antenna behind the surface the tag is stuck to; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    backscatter_loss_db: 10   # [0, 30] dB, modulation efficiency of the tag's backscatter; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    reader_sensitivity_dbm: -80   # [-100, -40] dBm, weakest reply the reader decodes; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    reports_rssi: 0   # [0, 1] 1: reader reports RSS in dBm, 0: NaN; source: Vorst: detections only
    rssi_min_dbm: -80   # [-120, 0] dBm, lowest reported RSS (Liu: -80); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    rssi_max_dbm: -20   # [-120, 0] dBm, RSS saturates here (Liu: -35); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    rssi_step_db: 1   # [0, 10] dB, RSS quantization step (0: none); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    rssi_noise_db: 0.5   # [0, 10] dB, receiver measurement noise per read; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    reports_phase: 0   # [0, 1] 1: reader reports backscatter phase, 0: NaN; source: Vorst: detections only
    phase_noise_rad: 0.24   # [0, 3] rad, sd of the Gaussian phase noise per read at phase_noise_reference_dbm of received power; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_noise_slope_rad_per_db: 0.01   # [0, 0.2] rad/dB, the sd grows by this per dB the reply is weaker than the reference (0: constant); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_noise_reference_dbm: -65   # [-120, 0] dBm, received power of phase_noise_rad; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_noise_min_rad: 0.03   # [0, 3] rad, smallest sd of the phase noise (strong replies); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_step_rad: 0.0490874   # [0, 1] rad, resolution of the reported phase (0: none); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_multipath: 1   # [0, 1] 1: the phase is that of the direct + diffuse phasor (plane waves at the carrier), 0: of the direct path; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    phase_multipath_share: 1   # [0, 1] share of the diffuse power (diffuse_gain_db) that adds coherently to the phase at the antenna; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    shadowing_sigma_db: 2.8   # [0, 20] dB, indoor shadowing 3..6 dB; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    shadowing_correlation_m: 0.21   # [0.01, 20] m, correlation length of the field; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    shadowing_angle_correlation_deg: 20   # [0, 360] deg, correlation of the field over the antenna's heading (0: independent of it); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    fading_sigma_db: 0.7   # [0, 20] dB, fast fading per read (channel hopping, people); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    min_distance_m: 0.15   # [0.01, 1] m, Friis is clamped below (near field); source: physics: near field below ~ lambda / 2 (the M6e's 0.6 m stands for unknown heights)
    breakpoint_m: 4   # [0.1, 100] m, two-slope model: free space (Friis) up to here; source: Vorst Fig. 2: EQU range ~6-7 m (with exponent 3 beyond)
    path_loss_exponent_far: 3   # [1.5, 6] beyond the breakpoint (indoor clutter, 2.5..3.5); 3 reproduces 'range up to 8 m' (Liu) / 7 m (Vorst); source: Vorst Fig. 2: EQU range ~6-7 m
    diffuse_gain_db: -39   # [-200, 0] dB, one-way gain of the diffuse multipath at 1 m, added in power to the direct path (-200: off); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    diffuse_exponent: 1.1   # [0, 6] decay of the diffuse multipath, 10 n log10(d / 1 m) dB; source: Vorst Fig. 2: EQU range ~6-7 m: p99 read distance ~7 m on vorst_office_loop01 seed 3 (held out; 0.5: 10.3 m)
    phase_range_rad: 3.14159   # [0.1, 6.2832] rad, reported phase is modulo this: 2 pi, or pi for a reader with the pi ambiguity (ThingMagic M6e); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    hop_pseudo_random: 0   # [0, 1] 1: channels in a fixed pseudo-random order, 0: table order; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    channel_dwell_s: 0   # [0, 10] s on one channel before hopping (0: a new channel every antenna dwell); source: chosen: one channel per 0.15 s antenna dwell (Vorst does not state it; keeps the reproduction's reads)
    dwell_time_s: 0.15   # [0.001, 10] s, time the reader spends on one antenna per round; source: Vorst: an inquiry every ~0.7 s over 4 antennas (8123 fingerprints in 68 min)
    antenna_switch_s: 0.02   # [0, 1] s, antenna multiplexer switching time; source: Vorst: round time ~0.7 s (chosen split)
    round_overhead_s: 0.02   # [0, 2] s, report generation and host transfer per round; source: Vorst: round time ~0.7 s (chosen split)
    timing_jitter_s: 0.005   # [0, 1] s, uniform jitter of each dwell; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    per_tag_time_s: 0.005   # [0.0001, 1] s, Gen2 singulation time per tag: dwell capacity; source: chosen: older Gen2 reader
    miss_probability: 0.02   # [0, 1] probability a powered tag's reply is lost; source: chosen: a 0.15 s dwell spans several Gen2 cycles, the M6e's per-cycle loss does not carry over
    miss_per_tag: 0.002   # [0, 1] extra miss probability per other tag in the field (collisions); source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    miss_max: 0.5   # [0, 1] upper limit of the miss probability; source: = thingmagic_m6e (the paper does not state it; taken from the fitted real reader)
    ghost_rate: 0.01   # [0, 10] expected ghost reads (far tags via reflections) per dwell; source: chosen (reflections)
    channels_hz: [8.657e+08, 8.663e+08, 8.669e+08, 8.675e+08]   # Hz, the channels (set by hop_table unless it is custom); source: Vorst: Tübingen, ETSI EN 302 208
    hop_table: etsi   # fcc | etsi (ChannelHopper.h) | custom: channels_hz as given; source: Vorst: Tübingen, ETSI EN 302 208
  thingmagic_m6e:
    ports: 4   # [1, 64] antenna ports (Speedway R1000: 4, ALR-8780: 4); source: datasheet (M6e: 4 ports); the recording uses one
    tx_power_dbm: 30   # [0, 33] dBm conducted at the port; R1000 max 30 dBm, ALR-8780 2 W EIRP; source: assumed: not recorded (M6e: 5..31.5 dBm); the diffuse gain is fitted given it
    cable_loss_db: 1   # [0, 10] dB, coax to the antenna, typical 1 dB; source: assumed: typical 1 dB coax
    antenna_gain_dbi: 6   # [-10, 15] dBi (dBic) peak gain of the circular patch; source: assumed: antenna not documented, a 6 dBic circular patch
    azimuth_beamwidth_deg: 60   # [10, 180] deg, -3 dB beamwidth in the antenna's x/y plane; source: fitted to lcas_alfie_long: RSS vs azimuth (front minus 60 deg)
    elevation_beamwidth_deg: 70   # [10, 180] deg, -3 dB beamwidth in the x/z plane; source: assumed = azimuth (2D recording: tags and antenna at z = 0)
    front_to_back_db: 20   # [0, 40] dB, 3GPP A_m: back-lobe attenuation; source: fitted to lcas_alfie_long: RSS front minus back (with the diffuse floor)
    polarization_loss_db: 3   # [0, 10] dB, circular reader antenna to linear tag: 3 dB; source: physics: circular antenna, linear tag
    tag_gain_dbi: 2.15   # [-10, 5] dBi, half-wave dipole peak 2.15 dBi; source: physics: half-wave dipole
    tag_pattern_floor_db: -15   # [-40, 0] dB, depth of the dipole null (real tags fill it); source: physics/chosen: real tags fill the dipole null
    tag_sensitivity_dbm: -17   # [-30, 0] dBm, chip power-up threshold (Alien Higgs-3 -18); source: datasheet class of 2016 EPC Gen2 chips (Monza 4 / Higgs-3: -17..-18 dBm)
    mounting_loss_mean_db: 3   # [0, 30] dB, detuning by the surface, per tag; source: chosen: 2 tags cannot give a mean (their own losses, 7 and 10 dB, are fitted in the world)
    mounting_loss_sigma_db: 1.5   # [0, 10] dB, tag-to-tag spread of the mounting loss; source: not measurable with 2 tags read; kept (chosen)
    backside_loss_db: 10   # [0, 40] dB, antenna behind the surface the tag is stuck to; source: chosen (tags of the recording have no known surface)
    backscatter_loss_db: 10   # [0, 30] dB, modulation efficiency of the tag's backscatter; source: physics: modulation efficiency ~ -10 dB
    reader_sensitivity_dbm: -80   # [-100, -40] dBm, weakest reply the reader decodes; source: fitted to lcas_alfie_long: lowest RSS -79 dBm
    reports_rssi: 1   # [0, 1] 1: reader reports RSS in dBm, 0: NaN; source: recording: RSSI in dBm
    rssi_min_dbm: -80   # [-120, 0] dBm, lowest reported RSS (Liu: -80); source: fitted to lcas_alfie_long: lowest RSS -79 dBm
    rssi_max_dbm: -20   # [-120, 0] dBm, RSS saturates here (Liu: -35); source: fitted to lcas_alfie_long: highest RSS -29 dBm without a pile-up (no clipping seen)
    rssi_step_db: 1   # [0, 10] dB, RSS quantization step (0: none); source: fitted to lcas_alfie_long: integer dBm
    rssi_noise_db: 0.5   # [0, 10] dB, receiver measurement noise per read; source: fitted to lcas_alfie_long: RSS jitter at a standstill
    reports_phase: 1   # [0, 1] 1: reader reports backscatter phase, 0: NaN; source: recording: phase reported
    phase_noise_rad: 0.24   # [0, 3] rad, sd of the Gaussian phase noise per read at phase_noise_reference_dbm of received power; source: fitted to lcas_alfie_long: phase pairs at a standstill (<= 0.25 s, same channel): median 0.19 rad at -65..-60 dBm; with the slope, standstill jitter 0.146 rad on sim seed 1 (real 0.142)
    phase_noise_slope_rad_per_db: 0.01   # [0, 0.2] rad/dB, the sd grows by this per dB the reply is weaker than the reference (0: constant); source: fitted to lcas_alfie_long: standstill pair medians grow from 0.10 rad at -55..-50 dBm to 0.33 rad at -80..-75 dBm
    phase_noise_reference_dbm: -65   # [-120, 0] dBm, received power of phase_noise_rad; source: chosen: the middle of the recording's RSS
    phase_noise_min_rad: 0.03   # [0, 3] rad, smallest sd of the phase noise (strong replies); source: fitted to lcas_alfie_long: standstill pairs at -45..-30 dBm: at the quantization limit (median 0.05 rad)
    phase_step_rad: 0.0490874   # [0, 1] rad, resolution of the reported phase (0: none); source: fitted to lcas_alfie_long: 64 distinct phases in 0..177 deg: steps of 180/64 deg (reported in integer degrees)
    phase_multipath: 1   # [0, 1] 1: the phase is that of the direct + diffuse phasor (plane waves at the carrier), 0: of the direct path; source: physics: the diffuse field fitted to the RSS (diffuse_gain_db) is a sum of waves that bends the phase
    phase_multipath_share: 1   # [0, 1] share of the diffuse power (diffuse_gain_db) that adds coherently to the phase at the antenna; source: physics: all of it (see phase_noise_rad for the fit)
    shadowing_sigma_db: 2.8   # [0, 20] dB, indoor shadowing 3..6 dB; source: fitted to lcas_alfie_long: RSS residual sd x sqrt(share that stays in place) / 2 (one way)
    shadowing_correlation_m: 0.21   # [0.01, 20] m, correlation length of the field; source: fitted to lcas_alfie_long: correlation length of RSS residuals over displacement (same heading)
    shadowing_angle_correlation_deg: 20   # [0, 360] deg, correlation of the field over the antenna's heading (0: independent of it); source: fitted to lcas_alfie_long: correlation length of RSS residuals over heading change (same place)
    fading_sigma_db: 0.7   # [0, 20] dB, fast fading per read (channel hopping, people); source: fitted to lcas_alfie_long: RSS jitter at a standstill (RSS sees 2 x fading + receiver noise)
    min_distance_m: 0.6   # [0.01, 1] m, Friis is clamped below (near field); source: fitted to lcas_alfie_long: RSS stops rising below 0.5 m (heights unknown: the true distance hardly falls below it)
    breakpoint_m: 4   # [0.1, 100] m, two-slope model: free space (Friis) up to here; source: chosen: two-slope indoor model (the recording has no reads beyond 5 m)
    path_loss_exponent_far: 3   # [1.5, 6] beyond the breakpoint (indoor clutter, 2.5..3.5); 3 reproduces 'range up to 8 m' (Liu) / 7 m (Vorst); source: chosen: indoor clutter 2.5..3.5
    diffuse_gain_db: -39   # [-200, 0] dB, one-way gain of the diffuse multipath at 1 m, added in power to the direct path (-200: off); source: fitted to lcas_alfie_long: RSS behind the antenna (with tag 14's fitted mounting loss)
    diffuse_exponent: 0.4   # [0, 6] decay of the diffuse multipath, 10 n log10(d / 1 m) dB; source: fitted to lcas_alfie_long: RSS slope at 1.5-5 m
    phase_range_rad: 3.14159   # [0.1, 6.2832] rad, reported phase is modulo this: 2 pi, or pi for a reader with the pi ambiguity (ThingMagic M6e); source: fitted to lcas_alfie_long: phase in 0..3.09 rad (modulo pi)
    hop_pseudo_random: 0   # [0, 1] 1: channels in a fixed pseudo-random order, 0: table order; source: fitted to lcas_alfie_long: the channels come in table order 865.7, 866.3, 866.9, 867.5 MHz
    channel_dwell_s: 0.25   # [0, 10] s on one channel before hopping (0: a new channel every antenna dwell); source: fitted to lcas_alfie_long: a channel's reads last 0.25 s (median), the 4 channels repeat every 1.01 s
    dwell_time_s: 0.03   # [0.001, 10] s, time the reader spends on one antenna per round; source: fitted to lcas_alfie_long: read gaps of a lone tag (median 0.04 s): continuous inventory as short rounds
    antenna_switch_s: 0   # [0, 1] s, antenna multiplexer switching time; source: one antenna: no switching
    round_overhead_s: 0.005   # [0, 2] s, report generation and host transfer per round; source: fitted to lcas_alfie_long: read gaps (median 0.04 s)
    timing_jitter_s: 0.005   # [0, 1] s, uniform jitter of each dwell; source: chosen
    per_tag_time_s: 0.004   # [0.0001, 1] s, Gen2 singulation time per tag: dwell capacity; source: Gen2 singulation at 40 kbps Miller-4 ~ 2.5..4 ms (chosen)
    miss_probability: 0.2   # [0, 1] probability a powered tag's reply is lost; source: fitted to lcas_alfie_long: reads per tag per second while visible
    miss_per_tag: 0.002   # [0, 1] extra miss probability per other tag in the field (collisions); source: chosen: not measurable with 2 tags
    miss_max: 0.5   # [0, 1] upper limit of the miss probability; source: chosen
    ghost_rate: 0   # [0, 10] expected ghost reads (far tags via reflections) per dwell; source: fitted to lcas_alfie_long: no read of a tag out of range in 12,044 reads
    channels_hz: [8.657e+08, 8.663e+08, 8.669e+08, 8.675e+08]   # Hz, the channels (set by hop_table unless it is custom); source: recording: 865.7, 866.3, 866.9, 867.5 MHz (ETSI)
    hop_table: etsi   # fcc | etsi (ChannelHopper.h) | custom: channels_hz as given; source: recording: 865.7, 866.3, 866.9, 867.5 MHz (ETSI)
  thingmagic_m5e:
    ports: 4   # [1, 64] antenna ports (Speedway R1000: 4, ALR-8780: 4); source: datasheet (M5e: 4 ports); the recording uses one
    tx_power_dbm: 30   # [0, 33] dBm conducted at the port; R1000 max 30 dBm, ALR-8780 2 W EIRP; source: recording README: 30 dBm
    cable_loss_db: 1   # [0, 10] dB, coax to the antenna, typical 1 dB; source: = thingmagic_m6e (assumed: typical 1 dB coax)
    antenna_gain_dbi: 6   # [-10, 15] dBi (dBic) peak gain of the circular patch; source: = thingmagic_m6e (assumed: antenna not documented, a 6 dBic circular patch)
    azimuth_beamwidth_deg: 60   # [10, 180] deg, -3 dB beamwidth in the antenna's x/y plane; source: = thingmagic_m6e (fitted to lcas_alfie_long: RSS vs azimuth (front minus 60 deg))
    elevation_beamwidth_deg: 70   # [10, 180] deg, -3 dB beamwidth in the x/z plane; source: = thingmagic_m6e (assumed = azimuth (2D recording: tags and antenna at z = 0))
    front_to_back_db: 20   # [0, 40] dB, 3GPP A_m: back-lobe attenuation; source: = thingmagic_m6e (fitted to lcas_alfie_long: RSS front minus back (with the diffuse floor))
    polarization_loss_db: 3   # [0, 10] dB, circular reader antenna to linear tag: 3 dB; source: = thingmagic_m6e (physics: circular antenna, linear tag)
    tag_gain_dbi: 2.15   # [-10, 5] dBi, half-wave dipole peak 2.15 dBi; source: = thingmagic_m6e (physics: half-wave dipole)
    tag_pattern_floor_db: -15   # [-40, 0] dB, depth of the dipole null (real tags fill it); source: = thingmagic_m6e (physics/chosen: real tags fill the dipole null)
    tag_sensitivity_dbm: -17   # [-30, 0] dBm, chip power-up threshold (Alien Higgs-3 -18); source: = thingmagic_m6e (datasheet class of 2016 EPC Gen2 chips (Monza 4 / Higgs-3: -17..-18 dBm))
    mounting_loss_mean_db: 3   # [0, 30] dB, detuning by the surface, per tag; source: = thingmagic_m6e (chosen: 2 tags cannot give a mean (their own losses, 7 and 10 dB, are fitted in the world))
    mounting_loss_sigma_db: 1.5   # [0, 10] dB, tag-to-tag spread of the mounting loss; source: = thingmagic_m6e (not measurable with 2 tags read; kept (chosen))
    backside_loss_db: 10   # [0, 40] dB, antenna behind the surface the tag is stuck to; source: = thingmagic_m6e (chosen (tags of the recording have no known surface))
    backscatter_loss_db: 10   # [0, 30] dB, modulation efficiency of the tag's backscatter; source: = thingmagic_m6e (physics: modulation efficiency ~ -10 dB)
    reader_sensitivity_dbm: -80   # [-100, -40] dBm, weakest reply the reader decodes; source: = thingmagic_m6e (fitted to lcas_alfie_long: lowest RSS -79 dBm)
    reports_rssi: 0   # [0, 1] 1: reader reports RSS in dBm, 0: NaN; source: refused: raw units (76..106) without a documented dBm conversion
    rssi_min_dbm: -80   # [-120, 0] dBm, lowest reported RSS (Liu: -80); source: = thingmagic_m6e (fitted to lcas_alfie_long: lowest RSS -79 dBm)
    rssi_max_dbm: -20   # [-120, 0] dBm, RSS saturates here (Liu: -35); source: = thingmagic_m6e (fitted to lcas_alfie_long: highest RSS -29 dBm without a pile-up (no clipping seen))
    rssi_step_db: 1   # [0, 10] dB, RSS quantization step (0: none); source: = thingmagic_m6e (fitted to lcas_alfie_long: integer dBm)
    rssi_noise_db: 0.5   # [0, 10] dB, receiver measurement noise per read; source: = thingmagic_m6e (fitted to lcas_alfie_long: RSS jitter at a standstill)
    reports_phase: 0   # [0, 1] 1: reader reports backscatter phase, 0: NaN; source: recording: no phase
    phase_noise_rad: 0.24   # [0, 3] rad, sd of the Gaussian phase noise per read at phase_noise_reference_dbm of received power; source: = thingmagic_m6e (fitted to lcas_alfie_long: phase pairs at a standstill (<= 0.25 s, same channel): median 0.19 rad at -65..-60 dBm; with the slope, standstill jitter 0.146 rad on sim seed 1 (real 0.142))
    phase_noise_slope_rad_per_db: 0.01   # [0, 0.2] rad/dB, the sd grows by this per dB the reply is weaker than the reference (0: constant); source: = thingmagic_m6e (fitted to lcas_alfie_long: standstill pair medians grow from 0.10 rad at -55..-50 dBm to 0.33 rad at -80..-75 dBm)
    phase_noise_reference_dbm: -65   # [-120, 0] dBm, received power of phase_noise_rad; source: = thingmagic_m6e (chosen: the middle of the recording's RSS)
    phase_noise_min_rad: 0.03   # [0, 3] rad, smallest sd of the phase noise (strong replies); source: = thingmagic_m6e (fitted to lcas_alfie_long: standstill pairs at -45..-30 dBm: at the quantization limit (median 0.05 rad))
    phase_step_rad: 0.0490874   # [0, 1] rad, resolution of the reported phase (0: none); source: = thingmagic_m6e (fitted to lcas_alfie_long: 64 distinct phases in 0..177 deg: steps of 180/64 deg (reported in integer degrees))
    phase_multipath: 1   # [0, 1] 1: the phase is that of the direct + diffuse phasor (plane waves at the carrier), 0: of the direct path; source: = thingmagic_m6e (physics: the diffuse field fitted to the RSS (diffuse_gain_db) is a sum of waves that bends the phase)
    phase_multipath_share: 1   # [0, 1] share of the diffuse power (diffuse_gain_db) that adds coherently to the phase at the antenna; source: = thingmagic_m6e (physics: all of it (see phase_noise_rad for the fit))
    shadowing_sigma_db: 2.8   # [0, 20] dB, indoor shadowing 3..6 dB; source: = thingmagic_m6e (fitted to lcas_alfie_long: RSS residual sd x sqrt(share that stays in place) / 2 (one way))
    shadowing_correlation_m: 0.21   # [0.01, 20] m, correlation length of the field; source: = thingmagic_m6e (fitted to lcas_alfie_long: correlation length of RSS residuals over displacement (same heading))
    shadowing_angle_correlation_deg: 20   # [0, 360] deg, correlation of the field over the antenna's heading (0: independent of it); source: = thingmagic_m6e (fitted to lcas_alfie_long: correlation length of RSS residuals over heading change (same place))
    fading_sigma_db: 0.7   # [0, 20] dB, fast fading per read (channel hopping, people); source: = thingmagic_m6e (fitted to lcas_alfie_long: RSS jitter at a standstill (RSS sees 2 x fading + receiver noise))
    min_distance_m: 0.6   # [0.01, 1] m, Friis is clamped below (near field); source: = thingmagic_m6e (fitted to lcas_alfie_long: RSS stops rising below 0.5 m (heights unknown: the true distance hardly falls below it))
    breakpoint_m: 4   # [0.1, 100] m, two-slope model: free space (Friis) up to here; source: = thingmagic_m6e (chosen: two-slope indoor model (the recording has no reads beyond 5 m))
    path_loss_exponent_far: 3   # [1.5, 6] beyond the breakpoint (indoor clutter, 2.5..3.5); 3 reproduces 'range up to 8 m' (Liu) / 7 m (Vorst); source: = thingmagic_m6e (chosen: indoor clutter 2.5..3.5)
    diffuse_gain_db: -39   # [-200, 0] dB, one-way gain of the diffuse multipath at 1 m, added in power to the direct path (-200: off); source: = thingmagic_m6e (fitted to lcas_alfie_long)
    diffuse_exponent: 2   # [0, 6] decay of the diffuse multipath, 10 n log10(d / 1 m) dB; source: fitted to duke_hallway_test1: read range (p99 2.9 m): the diffuse field of a hallway fades with distance
    phase_range_rad: 3.14159   # [0.1, 6.2832] rad, reported phase is modulo this: 2 pi, or pi for a reader with the pi ambiguity (ThingMagic M6e); source: = thingmagic_m6e (fitted to lcas_alfie_long: phase in 0..3.09 rad (modulo pi))
    hop_pseudo_random: 0   # [0, 1] 1: channels in a fixed pseudo-random order, 0: table order; source: = thingmagic_m6e (fitted to lcas_alfie_long: the channels come in table order 865.7, 866.3, 866.9, 867.5 MHz)
    channel_dwell_s: 0   # [0, 10] s on one channel before hopping (0: a new channel every antenna dwell); source: recording: no channel recorded; one channel per dwell (as before the phase model)
    dwell_time_s: 0.05   # [0.001, 10] s, time the reader spends on one antenna per round; source: recording README: 50 ms rounds
    antenna_switch_s: 0   # [0, 1] s, antenna multiplexer switching time; source: = thingmagic_m6e (one antenna: no switching)
    round_overhead_s: 0.06   # [0, 2] s, report generation and host transfer per round; source: fitted to duke_hallway_test1: round time (about 9 rounds/s)
    timing_jitter_s: 0.005   # [0, 1] s, uniform jitter of each dwell; source: = thingmagic_m6e (chosen)
    per_tag_time_s: 0.004   # [0.0001, 1] s, Gen2 singulation time per tag: dwell capacity; source: = thingmagic_m6e (Gen2 singulation at 40 kbps Miller-4 ~ 2.5..4 ms (chosen))
    miss_probability: 0.2   # [0, 1] probability a powered tag's reply is lost; source: fitted to duke_hallway_test1: reads per tag per second while visible
    miss_per_tag: 0.002   # [0, 1] extra miss probability per other tag in the field (collisions); source: = thingmagic_m6e (chosen: not measurable with 2 tags)
    miss_max: 0.5   # [0, 1] upper limit of the miss probability; source: = thingmagic_m6e (chosen)
    ghost_rate: 0   # [0, 10] expected ghost reads (far tags via reflections) per dwell; source: = thingmagic_m6e (fitted to lcas_alfie_long: no read of a tag out of range in 12,044 reads)
    channels_hz: [8.657e+08, 8.663e+08, 8.669e+08, 8.675e+08]   # Hz, the channels (set by hop_table unless it is custom); source: assumed ETSI like the M6e (the US M5e hops 902..928 MHz; the link budget hardly changes)
    hop_table: etsi   # fcc | etsi (ChannelHopper.h) | custom: channels_hz as given; source: assumed ETSI like the M6e (the US M5e hops 902..928 MHz; the link budget hardly changes)
hf_reader_presets:
  kts_srr1356:
    radius_m: 0.1   # [0.001, 1] m, detection circle radius; Heß & Röhrig: 0.100 at 15 mm height
    poll_period_s: 0.03   # [0.001, 10] s, reader poll period
    latency_s: 0.01   # [0, 1] s, mean delay sample -> host
    latency_jitter_s: 0.005   # [0, 1] s, uniform +- jitter of the delay
    detection_probability: 0.99   # [0, 1] probability of a read inside the area
    placement_sigma_m: 0.003   # [0, 0.1] m, tag placement noise per axis
    radius_sigma_m: 0.005   # [0, 0.05] m, per-tag spread of the detection radius
    mount_offset_sigma_m: 0.005   # [0, 0.05] m, field centre vs antenna frame per axis (per environment)
    tilt_deg: 2   # [0, 30] deg, antenna tilt about its y axis
    mount_height_m: 0.015   # [0, 0.2] m, antenna above the floor
    read_time_s: 0.015   # [0, 0.2] s, transaction time: the tag must be in the field at start and end
    duplicate_probability: 0.01   # [0, 1] probability a result is delivered twice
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
