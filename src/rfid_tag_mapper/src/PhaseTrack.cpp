#include "rfid_tag_mapper/PhaseTrack.h"

#include "rfid_tag_mapper/TagMapperParameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rfid_tag_mapper {

void PhaseTrackParams::validate() const {
  // The ranges are the tag mapper's table's (TagMapperParameters.cpp): written once.
  TagMapperParameters p;
  p.mapper.phase.track = *this;
  p.validate();
}

std::size_t PhaseTrack::reads() const {
  std::size_t n = 0;
  for (const auto& c : channels_) n += c.reads.size();
  return n;
}

std::optional<PhasePairInput> PhaseTrack::add(const PhaseRead& read, const PhaseTrackParams& params) {
  Channel* channel = nullptr;
  for (auto& c : channels_) {
    // Channels of a hop table are hundreds of kHz apart: 1 kHz tells them apart and absorbs float rounding.
    if (c.antenna == read.antenna && std::abs(c.frequency - read.frequency) < 1e3) channel = &c;
  }
  if (channel == nullptr) {
    channels_.push_back(Channel{read.antenna, read.frequency, {}});
    channel = &channels_.back();
  }
  auto& reads = channel->reads;
  // Time going back (a restarted bag): what is stored belongs to another timeline.
  if (!reads.empty() && read.stamp < reads.back().stamp) reads.clear();
  while (!reads.empty() && read.stamp - reads.front().stamp > params.max_baseline_time) reads.pop_front();

  Stored now{read.stamp, read.phase, read.rss, read.antenna_in_map.translation(), read.antenna_in_odom.has_value(),
             read.antenna_in_odom ? Eigen::Vector3d(read.antenna_in_odom->translation()) : Eigen::Vector3d::Zero()};
  std::optional<PhasePairInput> pair;
  for (const Stored& old : reads) {
    Eigen::Vector3d old_in_map = old.in_map;
    if (old.has_odom && now.has_odom) {
      old_in_map = read.antenna_in_map * (read.antenna_in_odom->inverse() * old.in_odom);
    }
    if ((now.in_map - old_in_map).norm() < params.min_baseline) continue;
    PhasePairInput p;
    p.antenna_new = now.in_map;
    p.antenna_old = old_in_map;
    p.dphi = read.phase - old.phase;
    p.wavenumber = 4.0 * M_PI * read.frequency / kSpeedOfLight;
    p.period = params.period;
    // The weaker read: its direct share of the reply bounds what the pair's phase difference can tell.
    p.rss = static_cast<float>(std::isnan(old.rss) ? read.rss : std::isnan(read.rss) ? old.rss : std::min(old.rss, read.rss));
    pair = p;
    break;  // the oldest one that is far enough: the widest baseline
  }
  reads.push_back(now);
  return pair;
}

}  // namespace rfid_tag_mapper
