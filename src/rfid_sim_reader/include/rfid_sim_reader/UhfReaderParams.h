// Parameters of the UHF reader model (one struct for every reader; presets select the hardware).
// Every number's source is in the table built by table() and in config/readers.yaml.
#pragma once

#include "rfid_core/ParameterTable.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace rfid_sim_reader {

struct UhfReaderParams {
  std::string model = "impinj_speedway_r1000";
  double ports = 4.0;  // antenna ports of the reader
  // Forward link.
  double tx_power_dbm = 30.0;
  double cable_loss_db = 1.0;
  double antenna_gain_dbi = 6.0;
  double azimuth_beamwidth_deg = 70.0;
  double elevation_beamwidth_deg = 70.0;
  double front_to_back_db = 20.0;
  double polarization_loss_db = 3.0;
  double tag_gain_dbi = 2.15;
  double tag_pattern_floor_db = -15.0;
  double tag_sensitivity_dbm = -17.0;
  double mounting_loss_mean_db = 3.0;
  double mounting_loss_sigma_db = 1.5;
  double backside_loss_db = 10.0;
  // Reverse link.
  double backscatter_loss_db = 10.0;
  double reader_sensitivity_dbm = -80.0;
  // Reported values.
  double reports_rssi = 1.0;  // 0/1
  double rssi_min_dbm = -80.0;
  double rssi_max_dbm = -35.0;
  double rssi_step_db = 1.0;
  double rssi_noise_db = 0.5;
  double reports_phase = 1.0;  // 0/1
  // Phase model (README "Phase"): reported phase = (4 pi f d / c + per-tag offset + per-antenna-and-channel
  // offset + noise) mod phase_range_rad, quantized to phase_step_rad; with phase_multipath the distance
  // term is the phase of the direct + diffuse phasor (the same two paths whose powers the RSS adds).
  double phase_noise_rad = 0.1;      // sd at phase_noise_reference_dbm of received power
  double phase_noise_slope_rad_per_db = 0.0;  // weaker replies are noisier: + this per dB below the reference
  double phase_noise_reference_dbm = -65.0;
  double phase_noise_min_rad = 0.0;  // the sd never falls below this (strong replies)
  double phase_step_rad = 0.0;       // reported phase resolution; 0: none
  double phase_multipath = 1.0;      // 0/1: the diffuse field bends the phase
  double phase_multipath_share = 1.0;  // share of the diffuse power that adds coherently at the antenna
  // Channel.
  double shadowing_sigma_db = 4.0;
  double shadowing_correlation_m = 0.5;
  double shadowing_angle_correlation_deg = 0.0;  // over the antenna's direction; 0: direction-independent
  double fading_sigma_db = 2.0;
  double min_distance_m = 0.15;
  double breakpoint_m = 4.0;
  double path_loss_exponent_far = 3.0;
  // Diffuse (reverberant) multipath: power that reaches the tag from every direction after reflections,
  // added in linear power to the direct path; no antenna or tag pattern, no obstacle loss (the tag's
  // mounting loss applies: detuning weakens whatever reaches the chip). What makes the
  // RSS of a real indoor read nearly flat with distance and lets tags behind the antenna be read.
  double diffuse_gain_db = -200.0;   // one-way path gain at 1 m; -200: off
  double diffuse_exponent = 0.0;     // decay with distance, 10 n log10(d / 1 m)
  double phase_range_rad = 2.0 * M_PI;  // reported phase modulo this (ThingMagic: pi)
  // Hop table: hop_table names a regulatory plan (ChannelHopper.h: fcc, etsi) and sets channels_hz;
  // "custom": channels_hz as given.
  std::string hop_table = "etsi";
  std::vector<double> channels_hz = {865.7e6, 866.3e6, 866.9e6, 867.5e6};
  double hop_pseudo_random = 0.0;  // 0/1: visit the channels in a fixed pseudo-random order (FCC requires it)
  double channel_dwell_s = 0.0;    // s on one channel; 0: a new channel on every antenna dwell
  // Inventory protocol and timing.
  double dwell_time_s = 0.25;
  double antenna_switch_s = 0.01;
  double round_overhead_s = 0.02;
  double timing_jitter_s = 0.005;
  double per_tag_time_s = 0.004;
  double miss_probability = 0.02;
  double miss_per_tag = 0.002;
  double miss_max = 0.5;
  double ghost_rate = 0.01;

  // Where each value of the preset comes from (paper, datasheet, "fitted to <recording>: <statistic>").
  std::map<std::string, std::string> sources;

  rfid_core::ParameterTable table();
  void validate();
  // Selects a named hop table (fcc, etsi): sets hop_table and channels_hz; throws ConfigError otherwise.
  void selectHopTable(const std::string& name);
  // Duration of one round over `antennas` antennas without jitter.
  double nominalRoundDuration(int antennas) const {
    return antennas * (dwell_time_s + antenna_switch_s) + round_overhead_s;
  }
};

// Presets by name: impinj_speedway_r1000, alien_alr8780, thingmagic_m6e, thingmagic_m5e. Throws rfid_core::ConfigError for unknown names.
UhfReaderParams uhfReaderPreset(const std::string& name);
const std::vector<std::string>& uhfReaderPresetNames();

}  // namespace rfid_sim_reader
