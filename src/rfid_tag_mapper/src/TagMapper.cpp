#include "rfid_tag_mapper/TagMapper.h"

#include "rfid_tag_mapper/TagMapperParameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <thread>

#include "rfid_tag_mapper/EpcHash.h"

namespace rfid_tag_mapper {

void TagMapperParams::validate() const {
  // The ranges are the tag mapper's table's (TagMapperParameters.cpp): written once. The filter adds the
  // checks of what it derives.
  TagMapperParameters p;
  p.mapper = *this;
  p.validate();
  filter.validate();
}

TagMapper::TagMapper(const TagMapperParams& params) : params_(params) {
  params_.filter.rss_likelihood = params_.observation != ObservationModel::kPhase;
  // The paper's filter is static: never resampled.
  if (params_.update == UpdateRule::kPaper) params_.filter.rss_resample_ess = 0.0;
  if (usesPhase()) {
    // The collapse and moved tests judge the cloud by the antenna model alone: once phase has pinned a tag
    // down to centimetres, a position the learned model calls (nearly) undetectable - a cell at its floor,
    // never read in training - "contradicts" every particle and the tag would be re-initialised uniformly,
    // throwing away what phase found. In the phase modes both are off (moved tags: unfinished).
    params_.filter.collapse_enabled = false;
    params_.filter.moved_after = 0.0;
    // Compact Gaussians (converge_std, judged on the RSS model's spread) would freeze a cloud that phase
    // pairs are still sharpening: a straight drive past a tag ends at 5 / 14 cm sd instead of < 2 cm. Off in
    // the phase modes, whatever compact.enabled says (the node's default turns it on for rss).
    params_.filter.compact_enabled = false;
  }
  params_.validate();
  if (!params_.phase.model_file.empty()) {
    params_.filter.phase_residual = std::make_shared<const PhaseResidualModel>(PhaseResidualModel::load(params_.phase.model_file));
  }
  filter_params_ = std::make_shared<const TagFilterParams>(params_.filter);
  partitions_.resize(params_.threads);
  for (auto& p : partitions_) p.kld = std::make_unique<KldSampler>(params_.kld);
}

TagMapper::~TagMapper() = default;

void TagMapper::setModel(std::shared_ptr<const rfid_sensor_model::AntennaModel> model) {
  flush();
  if (model) {
    // The spread floor of tags created from now on: the model's resolution (a uniform cell: edge / sqrt(12)).
    const double k = params_.update == UpdateRule::kDecorrelated ? params_.spread_floor_cells / std::sqrt(12.0) : 0.0;
    params_.filter.spread_floor = k * model->grid().cell_size;
    if (model->dims() == rfid_sensor_model::ModelDims::k2D) params_.filter.spread_floor.z() = k * model->grid().cell_size.x();
    // With phase the cloud resolves far below a model cell: its own floor.
    if (usesPhase()) params_.filter.spread_floor = Eigen::Vector3d::Constant(params_.phase.spread_floor);
    params_.filter.validate();  // once here: the filters share these and do not check them again
    filter_params_ = std::make_shared<const TagFilterParams>(params_.filter);
  }
  default_table_ = model ? std::make_shared<CellLikelihoodTable>(std::move(model), 512, params_.likelihood_exponent) : nullptr;
}

void TagMapper::setAntennaModel(const std::string& frame,
                                std::shared_ptr<const rfid_sensor_model::AntennaModel> model) {
  flush();
  if (model) {
    antenna_tables_[frame] = std::make_shared<CellLikelihoodTable>(std::move(model), 512, params_.likelihood_exponent);
  } else {
    antenna_tables_.erase(frame);
  }
}

const CellLikelihoodTable* TagMapper::tableFor(const std::string& frame) const {
  const auto it = antenna_tables_.find(frame);
  if (it != antenna_tables_.end()) return it->second.get();
  return default_table_.get();
}

bool TagMapper::ownsTag(const std::string& epc) const {
  return params_.shard_count == 1 ||
         epcHash(epc) % static_cast<std::uint64_t>(params_.shard_count) ==
             static_cast<std::uint64_t>(params_.shard_index);
}

int TagMapper::partitionOf(const std::string& epc) const {
  // A different mix of the hash than the shard's, so that the shard's tags spread over all partitions.
  return static_cast<int>((epcHash(epc) >> 17) % partitions_.size());
}

RoundStatus TagMapper::processRound(const rfid_sensor_model::InventoryRound& round, const PoseLookup& poses,
                                    const PoseLookup& odom_poses) {
  RoundStatus status;
  ++stats_.rounds;
  if (last_stamp_ >= 0.0 && round.stamp < last_stamp_) {
    status.time_jump_back = true;
    ++stats_.time_jumps_back;
  }
  last_stamp_ = round.stamp;
  const auto allowed = [&](const std::string& frame) { return usesAntenna(frame); };
  updateAntennaTracks(round, poses);

  // Valid detections grouped by tag (ordered by EPC: deterministic), and every antenna that saw the tag.
  struct TagReads {
    std::vector<DetectionInput> detections;
    std::vector<const std::string*> frames;  // antenna of each detection
    std::set<std::string> seen_by;
    double first_stamp = 0.0, last_stamp = 0.0;  // of the detections
    std::vector<PhasePairInput> phase_pairs;
    std::vector<std::pair<std::string, double>> pair_tracks;  // (antenna, frequency) of each pair
  };
  std::map<std::string, TagReads> by_tag;
  for (const auto& read : round.reads) {
    ++stats_.reads;
    if (!ownsTag(read.epc)) {
      ++stats_.reads_other_shard;
      continue;
    }
    if (!allowed(read.antenna)) {
      ++stats_.reads_filtered_antenna;
      continue;
    }
    auto& entry = by_tag[read.epc];
    entry.seen_by.insert(read.antenna);
    const CellLikelihoodTable* table = tableFor(read.antenna);
    if (table == nullptr) {
      ++stats_.reads_unknown_antenna;
      ++status.unknown_antenna;
      continue;
    }
    if (std::isnan(read.rssi)) {
      ++stats_.reads_nan_rss;
      ++status.nan_rss;
    } else if (!(read.rssi >= params_.rss_min && read.rssi <= params_.rss_max)) {
      ++stats_.reads_bad_rss;
      ++status.bad_rss;
      continue;
    }
    const double stamp = read.stamp > 0.0 ? read.stamp : round.stamp;
    const auto pose = poses(read.antenna, stamp);
    if (!pose || !pose->matrix().allFinite()) {
      ++stats_.reads_no_pose;
      ++status.no_pose;
      continue;
    }
    if (params_.min_update_distance > 0.0 && !farEnough(read.epc, read.antenna, pose->translation())) {
      ++stats_.detections_too_close;
      continue;
    }
    if (entry.detections.empty() || stamp < entry.first_stamp) entry.first_stamp = stamp;
    if (entry.detections.empty() || stamp > entry.last_stamp) entry.last_stamp = stamp;
    entry.detections.push_back(DetectionInput{table, *pose, read.rssi, 1.0f});
    entry.frames.push_back(&read.antenna);
    if (usesPhase()) {
      if (!std::isfinite(read.phase)) {
        ++stats_.reads_phase_nan;
      } else if (!(read.frequency > 0.0)) {
        ++stats_.reads_phase_no_channel;
      } else {
        PhaseRead pr{read.antenna, read.frequency, read.phase, stamp, *pose, std::nullopt, read.rssi};
        if (odom_poses) {
          const auto odom = odom_poses(read.antenna, stamp);
          if (odom && odom->matrix().allFinite()) pr.antenna_in_odom = *odom;
        }
        if (auto pair = phase_tracks_[read.epc].add(pr, params_.phase.track)) {
          if (phase_observer_) phase_observer_(read.epc, *pair);
          entry.phase_pairs.push_back(*pair);
          entry.pair_tracks.emplace_back(read.antenna, read.frequency);
        }
      }
    }
  }
  // The pairs of one (antenna, channel) in a round share the pair weight (reads of one dwell are one
  // observation, whatever the read rate).
  for (auto& [epc, entry] : by_tag) {
    for (std::size_t i = 0; i < entry.phase_pairs.size(); ++i) {
      int same = 0;
      for (const auto& t : entry.pair_tracks) same += t == entry.pair_tracks[i];
      entry.phase_pairs[i].weight = static_cast<float>(params_.phase.weight / same);
    }
  }
  if (params_.update == UpdateRule::kDecorrelated) {
    // The reads of one (tag, antenna) pair in this round share the pair's weight (from its first read's pose).
    for (auto& [epc, entry] : by_tag) {
      std::map<std::string, std::pair<double, int>> pair_weight;  // frame -> (weight, reads)
      for (std::size_t i = 0; i < entry.detections.size(); ++i) {
        auto it = pair_weight.find(*entry.frames[i]);
        if (it == pair_weight.end()) {
          pair_weight.emplace(*entry.frames[i],
                              std::make_pair(decorrelationWeight(epc, *entry.frames[i], entry.detections[i].antenna_in_map), 1));
        } else {
          ++it->second.second;
        }
      }
      for (std::size_t i = 0; i < entry.detections.size(); ++i) {
        const auto& w = pair_weight.at(*entry.frames[i]);
        entry.detections[i].weight = static_cast<float>(w.first / w.second);
      }
    }
  }

  // Queried antennas usable for non-detections (pose at the end of the round).
  std::vector<std::pair<std::string, MissInput>> queried;
  if (params_.negative_information && params_.observation != ObservationModel::kPhase) {
    std::set<std::string> seen;
    for (const auto& frame : round.antennas) {
      if (!seen.insert(frame).second || !allowed(frame)) continue;
      const CellLikelihoodTable* table = tableFor(frame);
      if (table == nullptr) continue;
      const auto pose = poses(frame, round.stamp);
      if (!pose || !pose->matrix().allFinite()) continue;
      queried.emplace_back(frame, MissInput{table, *pose});
    }
  }

  for (auto& [epc, entry] : by_tag) {
    if (entry.detections.empty()) continue;
    Work work;
    work.epc = epc;
    work.detections = std::move(entry.detections);
    work.first_stamp = entry.first_stamp;
    work.last_stamp = entry.last_stamp;
    work.round_stamp = round.stamp;
    stats_.phase_pairs += static_cast<long long>(entry.phase_pairs.size());
    work.phase_pairs = std::move(entry.phase_pairs);
    // Sect. VI: only a tag detected in this round gets the non-detections of the other antennas.
    for (const auto& [frame, miss] : queried) {
      if (entry.seen_by.count(frame) != 0) continue;
      if (params_.min_update_distance > 0.0 && !farEnough(epc, frame, miss.antenna_in_map.translation())) {
        ++stats_.misses_too_close;
        continue;
      }
      work.misses.push_back(miss);
      if (params_.update == UpdateRule::kDecorrelated) {
        work.misses.back().weight = static_cast<float>(decorrelationWeight(epc, frame, miss.antenna_in_map));
      }
    }
    partitions_[partitionOf(epc)].queue.push_back(std::move(work));
  }
  if (++queued_rounds_ >= params_.batch_rounds) flush();
  return status;
}

bool TagMapper::farEnough(const std::string& epc, const std::string& frame, const Eigen::Vector3d& position) {
  auto& last = last_update_[epc];
  for (auto& [f, p] : last) {
    if (f != frame) continue;
    if ((position - p).norm() <= params_.min_update_distance) return false;
    p = position;
    return true;
  }
  last.emplace_back(frame, position);
  return true;
}

double TagMapper::stretchFraction(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) const {
  const double moved = (to.translation() - from.translation()).norm();
  const double turned = Eigen::AngleAxisd(from.linear().transpose() * to.linear()).angle();
  return moved / params_.decorrelation_length + turned / params_.decorrelation_angle;
}

bool TagMapper::usesAntenna(const std::string& frame) const {
  return params_.antennas.empty() ||
         std::find(params_.antennas.begin(), params_.antennas.end(), frame) != params_.antennas.end();
}

void TagMapper::moveTrack(const std::string& frame, const Eigen::Isometry3d& pose) {
  AntennaTrack& track = antenna_tracks_[frame];
  if (track.round == stats_.rounds) return;
  if (track.round >= 0) {
    track.previous = track.current;
    track.has_previous = true;
  }
  track.current = pose;
  track.round = stats_.rounds;
}

void TagMapper::updateAntennaTracks(const rfid_sensor_model::InventoryRound& round, const PoseLookup& poses) {
  if (params_.update != UpdateRule::kDecorrelated) return;
  // The pose a single mapper's first weight of the round would take for each antenna: its first usable
  // detection in EPC order (then read order), at the read's stamp; an antenna without one that is queried
  // gets its non-detection pose (round stamp) when some tag of the round was read by another antenna only.
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < round.reads.size(); ++i) {
    const auto& read = round.reads[i];
    if (!usesAntenna(read.antenna) || tableFor(read.antenna) == nullptr) continue;
    if (!std::isnan(read.rssi) && !(read.rssi >= params_.rss_min && read.rssi <= params_.rss_max)) continue;
    usable.push_back(i);
  }
  std::stable_sort(usable.begin(), usable.end(),
                   [&](std::size_t a, std::size_t b) { return round.reads[a].epc < round.reads[b].epc; });
  std::set<std::string> tracked;
  for (const std::size_t i : usable) {
    const auto& read = round.reads[i];
    if (tracked.count(read.antenna) != 0) continue;
    const auto pose = poses(read.antenna, read.stamp > 0.0 ? read.stamp : round.stamp);
    if (!pose || !pose->matrix().allFinite()) continue;
    moveTrack(read.antenna, *pose);
    tracked.insert(read.antenna);
  }
  if (!params_.negative_information || usable.empty()) return;
  std::map<std::string, std::set<std::string>> read_by;  // EPC -> antennas (in `antennas`) that read it
  for (const auto& read : round.reads) {
    if (usesAntenna(read.antenna)) read_by[read.epc].insert(read.antenna);
  }
  std::set<std::string> detected;  // tags with a usable detection
  for (const std::size_t i : usable) detected.insert(round.reads[i].epc);
  for (const auto& frame : round.antennas) {
    if (tracked.count(frame) != 0 || !usesAntenna(frame) || tableFor(frame) == nullptr) continue;
    bool misses = false;
    for (const auto& epc : detected) misses = misses || read_by[epc].count(frame) == 0;
    if (!misses) continue;
    const auto pose = poses(frame, round.stamp);
    if (!pose || !pose->matrix().allFinite()) continue;
    moveTrack(frame, *pose);
    tracked.insert(frame);
  }
}

double TagMapper::decorrelationWeight(const std::string& epc, const std::string& frame, const Eigen::Isometry3d& pose) {
  // The antenna's own motion since its previous round (0 for its first round); updateAntennaTracks moved
  // the track already, this only covers a read it could not foresee.
  moveTrack(frame, pose);
  const AntennaTrack& track = antenna_tracks_[frame];
  const double per_round = track.has_previous ? stretchFraction(track.previous, track.current) : 0.0;
  auto& last = last_pose_[epc];
  for (auto& [f, p] : last) {
    if (f != frame) continue;
    const double since_last = stretchFraction(p, pose);
    p = pose;
    return std::min(1.0, since_last <= 1.0 ? since_last : per_round);
  }
  last.emplace_back(frame, pose);
  return std::min(1.0, per_round);
}

TagFilter& TagMapper::filterFor(Partition& p, const std::string& epc) {
  auto& slot = p.tags[epc];
  if (!slot) {
    slot = std::make_unique<TagFilter>(filter_params_, params_.seed * 0x9E3779B97F4A7C15ULL ^ epcHash(epc));
    ++p.stats.tags_created;
  }
  return *slot;
}

void TagMapper::thinDormant(Partition& p, double now) {
  const double before = now - params_.filter.dormant_after;
  for (auto& [epc, filter] : p.tags) {
    const auto seen = p.seen.find(epc);
    if (seen == p.seen.end() || seen->second.last >= before) continue;
    if (filter->makeDormant()) ++p.stats.dormant_thinned;
  }
}

void TagMapper::checkDormancy(Partition& p, double stamp) {
  const double period = params_.filter.dormant_after;
  if (period <= 0.0 || stamp < 0.0) return;
  // A stamp far behind the next check: the clock jumped back; start checking again from there.
  if (p.next_dormancy_check < 0.0 || stamp < p.next_dormancy_check - 2.0 * period) {
    p.next_dormancy_check = std::floor(stamp / period) * period;
  }
  if (stamp < p.next_dormancy_check) return;
  const double check = std::floor(stamp / period) * period;
  thinDormant(p, check);
  p.next_dormancy_check = check + period;
}

void TagMapper::runPartition(Partition& p) {
  for (const auto& work : p.queue) {
    checkDormancy(p, work.round_stamp);
    TagFilter& filter = filterFor(p, work.epc);
    const TagRoundReport r = filter.processRound(work.detections, work.misses, p.kld.get(), work.phase_pairs);
    if (r.resampled) ++p.stats.resamplings;
    if (r.woken) ++p.stats.dormant_woken;
    SeenTimes& seen = p.seen[work.epc];
    if (seen.first < 0.0 || work.first_stamp < seen.first) seen.first = work.first_stamp;
    if (work.last_stamp > seen.last) seen.last = work.last_stamp;
    p.stats.detections_applied += r.detections;
    p.stats.misses_applied += r.misses;
    if (r.reinitialized) {
      ++p.stats.reinitializations;
      p.events.push_back("tag " + work.epc + ": every particle contradicted " +
                         std::to_string(params_.filter.collapse_detections) +
                         " detections in a row; re-initialised around the antenna");
    }
    if (r.expanded) {
      ++p.stats.expansions;
      p.events.push_back("tag " + work.epc + ": detections disagree with its compact Gaussian; re-expanded");
    }
    if (r.compacted) ++p.stats.compactions;
    if (r.moved) {
      ++p.stats.moves;
      p.moved.push_back(work.epc);
      p.events.push_back("tag " + work.epc + ": read repeatedly where its estimate could hardly be read; flagged "
                         "moved and re-mapped");
    }
  }
  p.queue.clear();
}

void TagMapper::flush() {
  queued_rounds_ = 0;
  std::vector<Partition*> busy;
  for (auto& p : partitions_) {
    if (!p.queue.empty()) busy.push_back(&p);
  }
  if (busy.size() == 1) {
    runPartition(*busy.front());
  } else if (busy.size() > 1) {
    std::vector<std::thread> workers;
    for (std::size_t i = 1; i < busy.size(); ++i) workers.emplace_back([this, p = busy[i]] { runPartition(*p); });
    runPartition(*busy.front());
    for (auto& w : workers) w.join();
  }
  // Every partition also checks at the newest round's stamp (every shard sees every round): the clouds a
  // query finds thinned do not depend on which partition got the last work item.
  for (auto& p : partitions_) checkDormancy(p, last_stamp_);
  for (auto& p : partitions_) {
    stats_.detections_applied += p.stats.detections_applied;
    stats_.misses_applied += p.stats.misses_applied;
    stats_.tags_created += p.stats.tags_created;
    stats_.reinitializations += p.stats.reinitializations;
    stats_.expansions += p.stats.expansions;
    stats_.compactions += p.stats.compactions;
    stats_.moves += p.stats.moves;
    stats_.resamplings += p.stats.resamplings;
    stats_.dormant_thinned += p.stats.dormant_thinned;
    stats_.dormant_woken += p.stats.dormant_woken;
    p.stats = TagMapperStats{};
    events_.insert(events_.end(), p.events.begin(), p.events.end());
    p.events.clear();
    moved_tags_.insert(p.moved.begin(), p.moved.end());
    p.moved.clear();
  }
}

std::vector<TagEstimate> TagMapper::estimates() {
  flush();
  std::vector<TagEstimate> out;
  for (const auto& p : partitions_) {
    for (const auto& [epc, filter] : p.tags) {
      if (!filter->initialized()) continue;
      TagEstimate e;
      e.epc = epc;
      e.position = filter->mean();
      e.covariance = filter->covariance();
      e.detections = filter->detections();
      e.particles = filter->size();
      e.converged = filter->compact();
      e.moves = filter->moves();
      const auto seen = p.seen.find(epc);
      if (seen != p.seen.end()) {
        e.first_seen = seen->second.first;
        e.last_seen = seen->second.last;
      }
      out.push_back(std::move(e));
    }
  }
  std::sort(out.begin(), out.end(), [](const TagEstimate& a, const TagEstimate& b) { return a.epc < b.epc; });
  return out;
}

const TagFilter* TagMapper::filter(const std::string& epc) {
  flush();
  const auto& tags = partitions_[partitionOf(epc)].tags;
  const auto it = tags.find(epc);
  return it == tags.end() ? nullptr : it->second.get();
}

std::vector<std::string> TagMapper::epcs() {
  flush();
  std::vector<std::string> out;
  for (const auto& p : partitions_) {
    for (const auto& entry : p.tags) out.push_back(entry.first);
  }
  std::sort(out.begin(), out.end());
  return out;
}

int TagMapper::load(const std::vector<TagEstimate>& tags) {
  resetAll();  // also forgets the positions of the last updates
  int kept = 0;
  for (const auto& t : tags) {
    if (!ownsTag(t.epc)) continue;
    if (!t.position.allFinite() || !t.covariance.allFinite()) continue;
    Partition& p = partitions_[partitionOf(t.epc)];
    TagFilter& filter = filterFor(p, t.epc);
    filter.restoreCompact(t.position, t.covariance);
    filter.setDetections(t.detections);
    filter.setMoves(t.moves);
    if (t.first_seen >= 0.0 || t.last_seen >= 0.0) p.seen[t.epc] = SeenTimes{t.first_seen, t.last_seen};
    if (t.moves > 0) moved_tags_.insert(t.epc);
    ++kept;
  }
  for (auto& p : partitions_) p.stats.tags_created = 0;  // restored, not created by detections
  return kept;
}

bool TagMapper::resetTag(const std::string& epc) {
  flush();
  last_update_.erase(epc);
  last_pose_.erase(epc);
  phase_tracks_.erase(epc);
  moved_tags_.erase(epc);
  partitions_[partitionOf(epc)].seen.erase(epc);
  return partitions_[partitionOf(epc)].tags.erase(epc) > 0;
}

void TagMapper::resetAll() {
  flush();
  last_update_.clear();
  last_pose_.clear();
  antenna_tracks_.clear();
  phase_tracks_.clear();
  moved_tags_.clear();
  for (auto& p : partitions_) {
    p.tags.clear();
    p.seen.clear();
    p.next_dormancy_check = -1.0;
  }
}

std::size_t TagMapper::tagCount() {
  flush();
  std::size_t n = 0;
  for (const auto& p : partitions_) n += p.tags.size();
  return n;
}

std::size_t TagMapper::particleMemoryBytes() {
  flush();
  std::size_t bytes = 0;
  for (const auto& p : partitions_) {
    for (const auto& entry : p.tags) bytes += entry.second->memoryBytes();
  }
  return bytes;
}

std::vector<std::string> TagMapper::takeEvents() {
  flush();
  std::vector<std::string> out;
  out.swap(events_);
  return out;
}

}  // namespace rfid_tag_mapper
