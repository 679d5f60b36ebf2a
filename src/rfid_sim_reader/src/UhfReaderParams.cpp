#include "rfid_sim_reader/UhfReaderParams.h"

#include "rfid_sim_reader/ConfigError.h"

namespace rfid_sim_reader {

ParameterTable UhfReaderParams::table() {
  ParameterTable t("uhf reader '" + model + "'");
  t.add("ports", ports, 1.0, 64.0, "antenna ports (Speedway R1000: 4, ALR-8780: 4)");
  t.add("tx_power_dbm", tx_power_dbm, 0.0, 33.0, "dBm conducted at the port; R1000 max 30 dBm, ALR-8780 2 W EIRP");
  t.add("cable_loss_db", cable_loss_db, 0.0, 10.0, "dB, coax to the antenna, typical 1 dB");
  t.add("antenna_gain_dbi", antenna_gain_dbi, -10.0, 15.0, "dBi (dBic) peak gain of the circular patch");
  t.add("azimuth_beamwidth_deg", azimuth_beamwidth_deg, 10.0, 180.0, "deg, -3 dB beamwidth in the antenna's x/y plane");
  t.add("elevation_beamwidth_deg", elevation_beamwidth_deg, 10.0, 180.0, "deg, -3 dB beamwidth in the x/z plane");
  t.add("front_to_back_db", front_to_back_db, 0.0, 40.0, "dB, 3GPP A_m: back-lobe attenuation");
  t.add("polarization_loss_db", polarization_loss_db, 0.0, 10.0, "dB, circular reader antenna to linear tag: 3 dB");
  t.add("tag_gain_dbi", tag_gain_dbi, -10.0, 5.0, "dBi, half-wave dipole peak 2.15 dBi");
  t.add("tag_pattern_floor_db", tag_pattern_floor_db, -40.0, 0.0, "dB, depth of the dipole null (real tags fill it)");
  t.add("tag_sensitivity_dbm", tag_sensitivity_dbm, -30.0, 0.0, "dBm, chip power-up threshold (Alien Higgs-3 -18)");
  t.add("mounting_loss_mean_db", mounting_loss_mean_db, 0.0, 30.0, "dB, detuning by the surface, per tag");
  t.add("mounting_loss_sigma_db", mounting_loss_sigma_db, 0.0, 10.0, "dB, tag-to-tag spread of the mounting loss");
  t.add("backside_loss_db", backside_loss_db, 0.0, 40.0, "dB, antenna behind the surface the tag is stuck to");
  t.add("backscatter_loss_db", backscatter_loss_db, 0.0, 30.0, "dB, modulation efficiency of the tag's backscatter");
  t.add("reader_sensitivity_dbm", reader_sensitivity_dbm, -100.0, -40.0, "dBm, weakest reply the reader decodes");
  t.add("reports_rssi", reports_rssi, 0.0, 1.0, "1: reader reports RSS in dBm, 0: NaN");
  t.add("rssi_min_dbm", rssi_min_dbm, -120.0, 0.0, "dBm, lowest reported RSS (Liu: -80)");
  t.add("rssi_max_dbm", rssi_max_dbm, -120.0, 0.0, "dBm, RSS saturates here (Liu: -35)");
  t.add("rssi_step_db", rssi_step_db, 0.0, 10.0, "dB, RSS quantization step (0: none)");
  t.add("rssi_noise_db", rssi_noise_db, 0.0, 10.0, "dB, receiver measurement noise per read");
  t.add("reports_phase", reports_phase, 0.0, 1.0, "1: reader reports backscatter phase, 0: NaN");
  t.add("phase_noise_rad", phase_noise_rad, 0.0, 3.0, "rad, phase noise per read");
  t.add("shadowing_sigma_db", shadowing_sigma_db, 0.0, 20.0, "dB, indoor shadowing 3..6 dB");
  t.add("shadowing_correlation_m", shadowing_correlation_m, 0.01, 20.0, "m, correlation length of the field");
  t.add("fading_sigma_db", fading_sigma_db, 0.0, 20.0, "dB, fast fading per read (channel hopping, people)");
  t.add("min_distance_m", min_distance_m, 0.01, 1.0, "m, Friis is clamped below (near field)");
  t.add("breakpoint_m", breakpoint_m, 0.1, 100.0, "m, two-slope model: free space (Friis) up to here");
  t.add("path_loss_exponent_far", path_loss_exponent_far, 1.5, 6.0,
        "beyond the breakpoint (indoor clutter, 2.5..3.5); 3 reproduces 'range up to 8 m' (Liu) / 7 m (Vorst)");
  t.add("dwell_time_s", dwell_time_s, 0.001, 10.0, "s, time the reader spends on one antenna per round");
  t.add("antenna_switch_s", antenna_switch_s, 0.0, 1.0, "s, antenna multiplexer switching time");
  t.add("round_overhead_s", round_overhead_s, 0.0, 2.0, "s, report generation and host transfer per round");
  t.add("timing_jitter_s", timing_jitter_s, 0.0, 1.0, "s, uniform jitter of each dwell");
  t.add("per_tag_time_s", per_tag_time_s, 0.0001, 1.0, "s, Gen2 singulation time per tag: dwell capacity");
  t.add("miss_probability", miss_probability, 0.0, 1.0, "probability a powered tag's reply is lost");
  t.add("miss_per_tag", miss_per_tag, 0.0, 1.0, "extra miss probability per other tag in the field (collisions)");
  t.add("miss_max", miss_max, 0.0, 1.0, "upper limit of the miss probability");
  t.add("ghost_rate", ghost_rate, 0.0, 10.0, "expected ghost reads (far tags via reflections) per dwell");
  return t;
}

void UhfReaderParams::validate() {
  table().validate();
  if (rssi_min_dbm >= rssi_max_dbm) throw ConfigError("uhf reader: rssi_min_dbm must be below rssi_max_dbm");
  if (channels_hz.empty()) throw ConfigError("uhf reader: channels_hz must not be empty");
  for (double f : channels_hz)
    if (!(f >= 100e6 && f <= 6e9)) throw ConfigError("uhf reader: channels_hz entries must be in [100 MHz, 6 GHz]");
}

UhfReaderParams uhfReaderPreset(const std::string& name) {
  UhfReaderParams p;
  if (name == "impinj_speedway_r1000") {
    // Liu et al. 2013: Impinj Speedway R1000, RSS -35..-80 dBm, range up to 8 m, Alien Squiggle tags,
    // Tübingen (ETSI EN 302 208: 4 channels 865.7..867.5 MHz, 2 W ERP = 30 dBm + 6 dBi - 1 dB).
    p.model = name;
    return p;
  }
  if (name == "alien_alr8780") {
    // Vorst & Zell: Alien ALR-8780 (EU), 2 W EIRP = 33 dBm: 28 dBm - 1 dB cable + 6 dBic antenna;
    // range up to 7 m; inquiries every ~0.7 s over 4 antennas; the reader reports no RSS in dBm
    // (the paper uses detections only); tags of that generation (Higgs-2 class): -15 dBm.
    p.model = name;
    p.tx_power_dbm = 28.0;
    p.tag_sensitivity_dbm = -15.0;
    p.reports_rssi = 0.0;
    p.reports_phase = 0.0;
    p.dwell_time_s = 0.15;
    p.antenna_switch_s = 0.02;
    p.round_overhead_s = 0.02;
    p.per_tag_time_s = 0.005;
    return p;
  }
  throw ConfigError("unknown uhf reader preset '" + name + "' (known: impinj_speedway_r1000, alien_alr8780)");
}

}  // namespace rfid_sim_reader
