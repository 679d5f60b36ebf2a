// The live UHF reader's round clock: rounds over every scenario antenna, back to back, each simulated once
// the true poses of its whole duration are known. The same loop as sim_uhf_reader's (same start, same
// order, same draws), so that a node built on it publishes the rounds sim_uhf_reader would for a seed.
#pragma once

#include "NodeSetup.h"
#include "rfid_sim_reader/Scenario.h"
#include "rfid_sim_reader/UhfReader.h"

#include <vector>

namespace rfid_sim_reader {

class UhfRoundLoop {
 public:
  UhfRoundLoop(const Scenario& scenario, UhfReader& reader) : reader_(reader), mounts_(scenario.uhf_antennas) {
    have_.assign(mounts_.size(), false);
    for (std::size_t i = 0; i < mounts_.size(); ++i) order_.push_back(static_cast<int>(i));
    max_round_ = mounts_.size() * (scenario.uhf.dwell_time_s + scenario.uhf.timing_jitter_s +
                                   scenario.uhf.antenna_switch_s) + scenario.uhf.round_overhead_s;
  }

  // False while the antenna mounts (tf) or the true poses are missing.
  bool ready(const tf2_ros::Buffer& tf, const GroundTruthListener& truth) {
    bool all = true;
    for (std::size_t i = 0; i < mounts_.size(); ++i) {
      if (!have_[i]) have_[i] = lookupMount(tf, "base_link", mounts_[i].frame, mounts_[i].pose);
      all = all && have_[i];
    }
    return all && truth.ready();
  }

  // Every round whose poses are known, in order.
  template <class Publish>
  void run(const GroundTruthListener& truth, Publish&& publish) {
    if (next_start_ < 0.0) next_start_ = truth.history().newest();
    while (truth.history().newest() >= next_start_ + max_round_) {
      const SimInventory inv = reader_.inventoryRound(next_start_, order_, [&](int a, double t) {
        return truth.history().at(t).isometry() * mounts_[static_cast<std::size_t>(a)].pose;
      });
      publish(inv);
      next_start_ = inv.stamp;
    }
  }

  const std::vector<AntennaMount>& mounts() const { return mounts_; }

 private:
  UhfReader& reader_;
  std::vector<AntennaMount> mounts_;
  std::vector<bool> have_;
  std::vector<int> order_;
  double max_round_ = 0.0;
  double next_start_ = -1.0;
};

}  // namespace rfid_sim_reader
