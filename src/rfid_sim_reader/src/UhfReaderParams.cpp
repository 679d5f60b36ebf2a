#include "rfid_sim_reader/UhfReaderParams.h"

#include "rfid_core/ConfigError.h"
#include "rfid_sim_reader/ChannelHopper.h"

#include <stdexcept>

namespace rfid_sim_reader {

rfid_core::ParameterTable UhfReaderParams::table() {
  rfid_core::ParameterTable t("uhf reader '" + model + "'");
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
  t.add("phase_noise_rad", phase_noise_rad, 0.0, 3.0,
        "rad, sd of the Gaussian phase noise per read at phase_noise_reference_dbm of received power");
  t.add("phase_noise_slope_rad_per_db", phase_noise_slope_rad_per_db, 0.0, 0.2,
        "rad/dB, the sd grows by this per dB the reply is weaker than the reference (0: constant)");
  t.add("phase_noise_reference_dbm", phase_noise_reference_dbm, -120.0, 0.0, "dBm, received power of phase_noise_rad");
  t.add("phase_noise_min_rad", phase_noise_min_rad, 0.0, 3.0, "rad, smallest sd of the phase noise (strong replies)");
  t.add("phase_step_rad", phase_step_rad, 0.0, 1.0, "rad, resolution of the reported phase (0: none)");
  t.add("phase_multipath", phase_multipath, 0.0, 1.0,
        "1: the phase is that of the direct + diffuse phasor (plane waves at the carrier), 0: of the direct path");
  t.add("phase_multipath_share", phase_multipath_share, 0.0, 1.0,
        "share of the diffuse power (diffuse_gain_db) that adds coherently to the phase at the antenna");
  t.add("shadowing_sigma_db", shadowing_sigma_db, 0.0, 20.0, "dB, indoor shadowing 3..6 dB");
  t.add("shadowing_correlation_m", shadowing_correlation_m, 0.01, 20.0, "m, correlation length of the field");
  t.add("shadowing_angle_correlation_deg", shadowing_angle_correlation_deg, 0.0, 360.0,
        "deg, correlation of the field over the antenna's heading (0: independent of it)");
  t.add("fading_sigma_db", fading_sigma_db, 0.0, 20.0, "dB, fast fading per read (channel hopping, people)");
  t.add("min_distance_m", min_distance_m, 0.01, 1.0, "m, Friis is clamped below (near field)");
  t.add("breakpoint_m", breakpoint_m, 0.1, 100.0, "m, two-slope model: free space (Friis) up to here");
  t.add("path_loss_exponent_far", path_loss_exponent_far, 1.5, 6.0,
        "beyond the breakpoint (indoor clutter, 2.5..3.5); 3 reproduces 'range up to 8 m' (Liu) / 7 m (Vorst)");
  t.add("diffuse_gain_db", diffuse_gain_db, -200.0, 0.0,
        "dB, one-way gain of the diffuse multipath at 1 m, added in power to the direct path (-200: off)");
  t.add("diffuse_exponent", diffuse_exponent, 0.0, 6.0, "decay of the diffuse multipath, 10 n log10(d / 1 m) dB");
  t.add("phase_range_rad", phase_range_rad, 0.1, 6.2832, "rad, reported phase is modulo this: 2 pi, or pi for a reader with the pi ambiguity (ThingMagic M6e)");
  t.add("hop_pseudo_random", hop_pseudo_random, 0.0, 1.0, "1: channels in a fixed pseudo-random order, 0: table order");
  t.add("channel_dwell_s", channel_dwell_s, 0.0, 10.0, "s on one channel before hopping (0: a new channel every antenna dwell)");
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
  try {
    table().validate();
  } catch (const std::invalid_argument& e) {  // the simulator refuses every bad configuration as ConfigError
    throw rfid_core::ConfigError(e.what());
  }
  if (rssi_min_dbm >= rssi_max_dbm) throw rfid_core::ConfigError("uhf reader: rssi_min_dbm must be below rssi_max_dbm");
  if (channels_hz.empty()) throw rfid_core::ConfigError("uhf reader: channels_hz must not be empty");
  for (double f : channels_hz)
    if (!(f >= 100e6 && f <= 6e9)) throw rfid_core::ConfigError("uhf reader: channels_hz entries must be in [100 MHz, 6 GHz]");
}

void UhfReaderParams::selectHopTable(const std::string& name) {
  channels_hz = hopTableFrequencies(name);
  hop_table = name;
}

namespace {

// Sets a preset's value and says where it comes from.
void set(UhfReaderParams& p, const std::string& key, double value, const std::string& source) {
  const rfid_core::ParameterTable t = p.table();
  const rfid_core::ParameterEntry* e = t.find(key);
  if (!e) throw rfid_core::ConfigError("uhfReaderPreset: no parameter '" + key + "'");
  e->set(YAML::Node(value), [&key](const std::string& problem) {
    throw rfid_core::ConfigError("uhfReaderPreset: '" + key + "' " + problem);
  });
  p.sources[key] = source;
}

const char* kLcas = "fitted to lcas_alfie_long: ";
const char* kFromM6e = "= thingmagic_m6e (the paper does not state it; taken from the fitted real reader)";

// The ThingMagic M6e as measured on the L-CAS recording (README "Calibration": how the fit was done).
// Values the recording cannot tell are marked assumed, with the reason.
UhfReaderParams thingmagicM6e() {
  UhfReaderParams p;
  p.model = "thingmagic_m6e";
  const std::string f = kLcas;
  set(p, "ports", 4, "datasheet (M6e: 4 ports); the recording uses one");
  set(p, "tx_power_dbm", 30, "assumed: not recorded (M6e: 5..31.5 dBm); the diffuse gain is fitted given it");
  set(p, "cable_loss_db", 1, "assumed: typical 1 dB coax");
  set(p, "antenna_gain_dbi", 6, "assumed: antenna not documented, a 6 dBic circular patch");
  set(p, "azimuth_beamwidth_deg", 60, f + "RSS vs azimuth (front minus 60 deg)");
  set(p, "elevation_beamwidth_deg", 70, "assumed = azimuth (2D recording: tags and antenna at z = 0)");
  set(p, "front_to_back_db", 20, f + "RSS front minus back (with the diffuse floor)");
  set(p, "polarization_loss_db", 3, "physics: circular antenna, linear tag");
  set(p, "tag_gain_dbi", 2.15, "physics: half-wave dipole");
  set(p, "tag_pattern_floor_db", -15, "physics/chosen: real tags fill the dipole null");
  set(p, "tag_sensitivity_dbm", -17, "datasheet class of 2016 EPC Gen2 chips (Monza 4 / Higgs-3: -17..-18 dBm)");
  set(p, "mounting_loss_mean_db", 3, "chosen: 2 tags cannot give a mean (their own losses, 7 and 10 dB, are fitted in the world)");
  set(p, "mounting_loss_sigma_db", 1.5, "not measurable with 2 tags read; kept (chosen)");
  set(p, "backside_loss_db", 10, "chosen (tags of the recording have no known surface)");
  set(p, "backscatter_loss_db", 10, "physics: modulation efficiency ~ -10 dB");
  set(p, "reader_sensitivity_dbm", -80, f + "lowest RSS -79 dBm");
  set(p, "reports_rssi", 1, "recording: RSSI in dBm");
  set(p, "rssi_min_dbm", -80, f + "lowest RSS -79 dBm");
  set(p, "rssi_max_dbm", -20, f + "highest RSS -29 dBm without a pile-up (no clipping seen)");
  set(p, "rssi_step_db", 1, f + "integer dBm");
  set(p, "rssi_noise_db", 0.5, f + "RSS jitter at a standstill");
  set(p, "reports_phase", 1, "recording: phase reported");
  set(p, "phase_noise_rad", 0.24, f + "phase pairs at a standstill (<= 0.25 s, same channel): median 0.19 rad at -65..-60 dBm; "
      "with the slope, standstill jitter 0.146 rad on sim seed 1 (real 0.142)");
  set(p, "phase_noise_slope_rad_per_db", 0.01, f + "standstill pair medians grow from 0.10 rad at -55..-50 dBm to 0.33 rad at -80..-75 dBm");
  set(p, "phase_noise_reference_dbm", -65, "chosen: the middle of the recording's RSS");
  set(p, "phase_noise_min_rad", 0.03, f + "standstill pairs at -45..-30 dBm: at the quantization limit (median 0.05 rad)");
  set(p, "phase_range_rad", M_PI, f + "phase in 0..3.09 rad (modulo pi)");
  set(p, "phase_step_rad", M_PI / 64.0,
      f + "64 distinct phases in 0..177 deg: steps of 180/64 deg (reported in integer degrees)");
  set(p, "phase_multipath", 1, "physics: the diffuse field fitted to the RSS (diffuse_gain_db) is a sum of waves that bends the phase");
  set(p, "phase_multipath_share", 1, "physics: all of it (see phase_noise_rad for the fit)");
  set(p, "hop_pseudo_random", 0, f + "the channels come in table order 865.7, 866.3, 866.9, 867.5 MHz");
  set(p, "channel_dwell_s", 0.25, f + "a channel's reads last 0.25 s (median), the 4 channels repeat every 1.01 s");
  set(p, "shadowing_sigma_db", 2.8, f + "RSS residual sd x sqrt(share that stays in place) / 2 (one way)");
  set(p, "shadowing_correlation_m", 0.21, f + "correlation length of RSS residuals over displacement (same heading)");
  set(p, "shadowing_angle_correlation_deg", 20, f + "correlation length of RSS residuals over heading change (same place)");
  set(p, "fading_sigma_db", 0.7, f + "RSS jitter at a standstill (RSS sees 2 x fading + receiver noise)");
  set(p, "min_distance_m", 0.6, f + "RSS stops rising below 0.5 m (heights unknown: the true distance hardly falls below it)");
  set(p, "breakpoint_m", 4, "chosen: two-slope indoor model (the recording has no reads beyond 5 m)");
  set(p, "path_loss_exponent_far", 3, "chosen: indoor clutter 2.5..3.5");
  set(p, "diffuse_gain_db", -39, f + "RSS behind the antenna (with tag 14's fitted mounting loss)");
  set(p, "diffuse_exponent", 0.4, f + "RSS slope at 1.5-5 m");
  set(p, "dwell_time_s", 0.03, f + "read gaps of a lone tag (median 0.04 s): continuous inventory as short rounds");
  set(p, "antenna_switch_s", 0, "one antenna: no switching");
  set(p, "round_overhead_s", 0.005, f + "read gaps (median 0.04 s)");
  set(p, "timing_jitter_s", 0.005, "chosen");
  set(p, "per_tag_time_s", 0.004, "Gen2 singulation at 40 kbps Miller-4 ~ 2.5..4 ms (chosen)");
  set(p, "miss_probability", 0.2, f + "reads per tag per second while visible");
  set(p, "miss_per_tag", 0.002, "chosen: not measurable with 2 tags");
  set(p, "miss_max", 0.5, "chosen");
  set(p, "ghost_rate", 0, f + "no read of a tag out of range in 12,044 reads");
  p.selectHopTable("etsi");
  p.sources["channels_hz"] = "recording: 865.7, 866.3, 866.9, 867.5 MHz (ETSI)";
  p.sources["hop_table"] = p.sources["channels_hz"];
  return p;
}

}  // namespace

const std::vector<std::string>& uhfReaderPresetNames() {
  static const std::vector<std::string> names = {"impinj_speedway_r1000", "alien_alr8780", "thingmagic_m6e",
                                                 "thingmagic_m5e"};
  return names;
}

UhfReaderParams uhfReaderPreset(const std::string& name) {
  if (name == "thingmagic_m6e") return thingmagicM6e();
  if (name == "thingmagic_m5e") {
    // The Duke hospirfidbot M5e: what the recording's timing and ranges tell; its RSSI is in raw units
    // without a documented dBm conversion, so the preset reports none (README "Calibration").
    UhfReaderParams p = thingmagicM6e();
    p.model = name;
    const std::string f = "fitted to duke_hallway_test1: ";
    for (auto& kv : p.sources) kv.second = "= thingmagic_m6e (" + kv.second + ")";
    set(p, "ports", 4, "datasheet (M5e: 4 ports); the recording uses one");
    set(p, "tx_power_dbm", 30, "recording README: 30 dBm");
    set(p, "reports_rssi", 0, "refused: raw units (76..106) without a documented dBm conversion");
    set(p, "reports_phase", 0, "recording: no phase");
    set(p, "channel_dwell_s", 0, "recording: no channel recorded; one channel per dwell (as before the phase model)");
    set(p, "dwell_time_s", 0.05, "recording README: 50 ms rounds");
    set(p, "round_overhead_s", 0.06, f + "round time (about 9 rounds/s)");
    set(p, "miss_probability", 0.2, f + "reads per tag per second while visible");
    set(p, "diffuse_gain_db", -39, "= thingmagic_m6e (fitted to lcas_alfie_long)");
    set(p, "diffuse_exponent", 2, f + "read range (p99 2.9 m): the diffuse field of a hallway fades with distance");
    p.sources["channels_hz"] = "assumed ETSI like the M6e (the US M5e hops 902..928 MHz; the link budget hardly changes)";
    p.sources["hop_table"] = p.sources["channels_hz"];
    return p;
  }
  UhfReaderParams p = thingmagicM6e();
  for (auto& kv : p.sources) kv.second = kFromM6e;
  if (name == "impinj_speedway_r1000") {
    // Liu et al. 2013: Impinj Speedway R1000, RSS -35..-80 dBm, range up to 8 m, Alien Squiggle tags,
    // Tübingen (ETSI EN 302 208: 4 channels 865.7..867.5 MHz, 2 W ERP = 30 dBm + 6 dBi - 1 dB).
    p.model = name;
    set(p, "tx_power_dbm", 30, "Liu: 2 W ERP = 30 dBm + 6 dBi - 1 dB (datasheet max 30 dBm)");
    set(p, "cable_loss_db", 1, "Liu: 2 W ERP (with 6 dBi); typical 1 dB");
    set(p, "antenna_gain_dbi", 6, "Liu: 2 W ERP; 6 dBic patch (datasheet class)");
    set(p, "tag_sensitivity_dbm", -17, "datasheet: Alien Squiggle (Higgs-3) -17..-18 dBm");
    set(p, "reader_sensitivity_dbm", -80, "Liu: RSS down to -80 dBm");
    set(p, "rssi_min_dbm", -80, "Liu: RSS -35..-80 dBm");
    set(p, "rssi_max_dbm", -35, "Liu: RSS -35..-80 dBm");
    set(p, "rssi_step_db", 1, "datasheet: Speedway reports integer dBm");
    set(p, "phase_range_rad", 2 * M_PI, "datasheet: Speedway reports 0..2 pi");
    set(p, "phase_step_rad", 2 * M_PI / 4096, "Impinj LLRP extension: RFPhaseAngle 12 bit, 0..4095 = 0..2 pi");
    set(p, "channel_dwell_s", 0, "chosen: one channel per 0.25 s antenna dwell (Liu does not state it; keeps the reproduction's reads)");
    set(p, "breakpoint_m", 4, "Liu: range up to 8 m (with exponent 3 beyond)");
    set(p, "path_loss_exponent_far", 3, "Liu: range up to 8 m");
    set(p, "dwell_time_s", 0.25, "Liu: >= 2000 rounds per ~20-minute log (0.54 s per round, 2 antennas)");
    set(p, "antenna_switch_s", 0.01, "Liu: round time (chosen split)");
    set(p, "round_overhead_s", 0.02, "Liu: round time (chosen split)");
    set(p, "ghost_rate", 0.01, "Liu mentions ghost reads (reflections); rate chosen");
    set(p, "min_distance_m", 0.15, "physics: near field below ~ lambda / 2 (the M6e's 0.6 m stands for unknown heights)");
    set(p, "diffuse_exponent", 1.3, "Liu: maximum read range up to 8 m: p99 read distance 8.0 m on liu_b110 seed 3 (held out; 0.4 of the M6e: 8.8 m)");
    set(p, "miss_probability", 0.02, "chosen: a 0.25 s dwell spans ~7 of the M6e's cycles, whose loss (0.2 each) does not carry over");
    p.sources["channels_hz"] = "Liu: Tübingen, ETSI EN 302 208";
    p.sources["hop_table"] = p.sources["channels_hz"];
    return p;
  }
  if (name == "alien_alr8780") {
    // Vorst & Zell: Alien ALR-8780 (EU), 2 W EIRP = 33 dBm: 28 dBm - 1 dB cable + 6 dBic antenna;
    // range up to 7 m; inquiries every ~0.7 s over 4 antennas; the reader reports no RSS in dBm
    // (the paper uses detections only); tags of that generation (Higgs-2 class): -15 dBm.
    p.model = name;
    set(p, "tx_power_dbm", 28, "Vorst: 2 W EIRP = 28 dBm - 1 dB + 6 dBic");
    set(p, "tag_sensitivity_dbm", -15, "datasheet class of Vorst's tags (Higgs-2 generation): -15 dBm");
    set(p, "reports_rssi", 0, "Vorst: detections only");
    set(p, "reports_phase", 0, "Vorst: detections only");
    set(p, "channel_dwell_s", 0, "chosen: one channel per 0.15 s antenna dwell (Vorst does not state it; keeps the reproduction's reads)");
    set(p, "breakpoint_m", 4, "Vorst Fig. 2: EQU range ~6-7 m (with exponent 3 beyond)");
    set(p, "path_loss_exponent_far", 3, "Vorst Fig. 2: EQU range ~6-7 m");
    set(p, "dwell_time_s", 0.15, "Vorst: an inquiry every ~0.7 s over 4 antennas (8123 fingerprints in 68 min)");
    set(p, "antenna_switch_s", 0.02, "Vorst: round time ~0.7 s (chosen split)");
    set(p, "round_overhead_s", 0.02, "Vorst: round time ~0.7 s (chosen split)");
    set(p, "per_tag_time_s", 0.005, "chosen: older Gen2 reader");
    set(p, "ghost_rate", 0.01, "chosen (reflections)");
    set(p, "min_distance_m", 0.15, "physics: near field below ~ lambda / 2 (the M6e's 0.6 m stands for unknown heights)");
    set(p, "diffuse_exponent", 1.1, "Vorst Fig. 2: EQU range ~6-7 m: p99 read distance ~7 m on vorst_office_loop01 seed 3 (held out; 0.5: 10.3 m)");
    set(p, "miss_probability", 0.02, "chosen: a 0.15 s dwell spans several Gen2 cycles, the M6e's per-cycle loss does not carry over");
    p.sources["channels_hz"] = "Vorst: Tübingen, ETSI EN 302 208";
    p.sources["hop_table"] = p.sources["channels_hz"];
    return p;
  }
  throw rfid_core::ConfigError("unknown uhf reader preset '" + name +
                    "' (known: impinj_speedway_r1000, alien_alr8780, thingmagic_m6e, thingmagic_m5e)");
}

}  // namespace rfid_sim_reader
