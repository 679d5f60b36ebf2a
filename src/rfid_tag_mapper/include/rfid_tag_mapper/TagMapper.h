// Maps every tag of a site: one TagFilter per EPC, fed inventory round by round with the antennas' poses in
// the map frame. Tags are independent, so they are split into a fixed number of partitions (by EPC hash)
// that worker threads process; every tag's generator is seeded from (seed, EPC), so the map does not depend
// on the number of threads or their timing. Sharding (shard_count / shard_index) keeps only this mapper's
// share of the tags, so several mappers can map one site.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <rfid_sensor_model/AntennaModel.h>
#include <rfid_sensor_model/InventoryRound.h>

#include "rfid_tag_mapper/CellLikelihoodTable.h"
#include "rfid_tag_mapper/KldSampler.h"
#include "rfid_tag_mapper/PhaseTrack.h"
#include "rfid_tag_mapper/TagFilter.h"

namespace rfid_tag_mapper {

// paper: every read is one independent observation (Liu et al. Eq. 3). decorrelated: reads of a tag by one
// antenna from nearby poses share their errors (multipath, tag gain, mounting), so the pair's reads over
// one stretch of travel count as one observation: a round's reads (or non-detection) of the pair get the
// weight min(1, s), shared among the reads, with s = moved / decorrelation_length + turned /
// decorrelation_angle for the antenna's motion since the pair's last update. When there is no last update
// or it is more than a stretch back (the pair's first update, or the first after a gap), s is the antenna's
// motion since its previous round instead: the stretch's reads then add up to 1, wherever it begins (a
// first read worth a whole stretch would pull the map towards where a tag was first read). The map then no
// longer depends on how often the reader reports a tag, only on the path.
enum class UpdateRule { kPaper, kDecorrelated };

// Defaults: these initializers; allowed ranges: the parameter table (TagMapperParameters.cpp), which every
// node, twin and config file reads. validate() here only guards the mapper's own preconditions.
// What weighs the particles (issue 16): rss = the learned antenna model (detection rate, RSS, non-detections);
// phase = phase differences of read pairs (PhaseTrack, PhaseLikelihood) only, detections just place a new
// cloud; rss+phase = both: the antenna model gives the coarse position (and resolves the mirror ambiguity
// about the path), phase sharpens it.
enum class ObservationModel { kRss, kPhase, kRssPhase };

// Phase settings of the mapper (the filter's share is in TagFilterParams: noise model, outliers, resampling).
struct PhaseMapperParams {
  PhaseTrackParams track;
  // Tempering: the pairs of one (tag, antenna, channel) in one round share this weight (so the read rate does
  // not count; pairs along a path are correlated through multipath and pose error, hence < 1). (0, 1].
  double weight = 1.0;
  // m per axis, [0, 10]: the published covariance's floor in the phase modes (replaces spread_floor cells:
  // phase resolves far below the antenna model's cells).
  // 0.5 m: chosen on held-out bags with the learned phase model (doc/PHASE.md; 0.05 before, on a simulator
  // without phase multipath).
  double spread_floor = 0.5;
  // PhaseResidualModel YAML (map_tags --learn-phase-model); "": the constant phase/noise. Loaded by the
  // TagMapper constructor into filter.phase_residual.
  std::string model_file;
};

struct TagMapperParams {
  TagFilterParams filter;
  ObservationModel observation = ObservationModel::kRss;
  PhaseMapperParams phase;
  UpdateRule update = UpdateRule::kDecorrelated;
  // m; 0.5 and spread_floor_cells 4 chosen in doc/CALIBRATION.md on the calibrated simulator with the antenna
  // model whose grid covers reads from behind (2.0 before: the uncalibrated simulator and the 2 m grid), with
  // the filter's regularised resampling (filter.rss_resample_ess; 6 cells without it).
  double decorrelation_length = 0.5;
  double decorrelation_angle = 0.5;   // rad
  // Times the antenna model's cell edge / sqrt(12), per axis: filter.spread_floor (decorrelated update
  // only; the paper's update publishes the cloud's own covariance).
  double spread_floor_cells = 4.0;
  KldParams kld;
  bool negative_information = true;  // Sect. VI
  double likelihood_exponent = 1.0;  // log-likelihoods are scaled by it (1 = the paper)
  // m: a tag is updated with a read (detection or non-detection) of an antenna only when that antenna
  // moved more than this since it last updated the tag; 0 = every read (the paper). Reads from (nearly) the
  // same pose share their errors (shadowing, tag orientation), so Eq. 3's independence does not hold for them.
  double min_update_distance = 0.0;
  int shard_count = 1;
  int shard_index = 0;
  int threads = 1;                   // worker threads (partitions of the tags)
  int batch_rounds = 1;              // rounds queued before the workers run (1: process at once, as the node)
  std::uint64_t seed = 0;
  double rss_min = -100.0;           // dBm: reads outside [rss_min, rss_max] are rejected
  double rss_max = 0.0;
  std::vector<std::string> antennas; // antenna frames to use; empty: every antenna with a model
  void validate() const;             // throws std::invalid_argument naming the parameter and its range
};

struct TagEstimate {
  std::string epc;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  long long detections = 0;
  int particles = 0;       // 0 for a compact Gaussian
  bool converged = false;  // kept as a compact Gaussian
  int moves = 0;           // times the tag was found moved and re-mapped (moved = moves > 0)
  // Stamps (s) of the tag's first and last detection; kNotSeen when unknown (maps written before they were
  // kept). Detections only: a non-detection does not say the tag is still there.
  static constexpr double kNotSeen = -1.0;
  double first_seen = kNotSeen;
  double last_seen = kNotSeen;
};

struct TagMapperStats {
  long long rounds = 0;
  long long reads = 0;
  long long detections_applied = 0;
  long long misses_applied = 0;
  long long reads_other_shard = 0;
  long long reads_filtered_antenna = 0;  // antenna not in the `antennas` list (not an error)
  long long reads_unknown_antenna = 0;   // no model for the antenna frame
  long long reads_no_pose = 0;
  long long reads_bad_rss = 0;           // outside [rss_min, rss_max] or infinite
  long long reads_nan_rss = 0;           // used as a detection without RSS
  long long detections_too_close = 0;    // skipped by min_update_distance
  long long misses_too_close = 0;        // skipped by min_update_distance
  long long time_jumps_back = 0;
  long long tags_created = 0;
  long long reinitializations = 0;       // collapsed clouds re-initialised
  long long expansions = 0;
  long long compactions = 0;
  long long moves = 0;                   // tags found moved and re-mapped
  long long reads_phase_nan = 0;         // phase modes: reads without phase (RSS only)
  long long reads_phase_no_channel = 0;  // phase modes: frequency 0 (unknown channel: RSS only)
  long long phase_pairs = 0;             // phase pairs formed and applied
  long long resamplings = 0;             // regularised resamplings after phase pairs
  long long dormant_thinned = 0;         // clouds thinned as dormant
  long long dormant_woken = 0;           // dormant clouds drawn back up at a detection
};

// Problems found in one round (for rate-limited logging by the caller).
struct RoundStatus {
  bool time_jump_back = false;
  int unknown_antenna = 0, no_pose = 0, bad_rss = 0, nan_rss = 0;
};

class TagMapper {
 public:
  // Pose of an antenna frame in the map at a time, or nothing when unknown.
  using PoseLookup = std::function<std::optional<Eigen::Isometry3d>(const std::string& frame, double stamp)>;

  explicit TagMapper(const TagMapperParams& params);
  ~TagMapper();
  const TagMapperParams& params() const { return params_; }

  // The model of every antenna without its own model.
  void setModel(std::shared_ptr<const rfid_sensor_model::AntennaModel> model);
  void setAntennaModel(const std::string& frame, std::shared_ptr<const rfid_sensor_model::AntennaModel> model);

  // Resolves poses now (the lookup is called from this thread only) and queues the work; it runs when
  // batch_rounds rounds are queued or at flush().
  // odom_poses (optional): the antenna in the odometry frame at a time; phase pairs then take their baseline
  // from the odometry (PhaseTrack.h). Empty function: the map poses.
  RoundStatus processRound(const rfid_sensor_model::InventoryRound& round, const PoseLookup& poses,
                           const PoseLookup& odom_poses = {});
  void flush();
  // Called with every phase pair as it is formed, before any filter sees it (learning: PhaseResidualLearner).
  using PhasePairObserver = std::function<void(const std::string& epc, const PhasePairInput& pair)>;
  void observePhasePairs(PhasePairObserver observer) { phase_observer_ = std::move(observer); }

  bool ownsTag(const std::string& epc) const;
  std::vector<TagEstimate> estimates();  // sorted by EPC (flushes first)
  const TagFilter* filter(const std::string& epc);  // nullptr if unknown (flushes first)
  std::vector<std::string> epcs();
  // Replaces the map by compact Gaussians (tags of other shards are skipped). Returns the tags kept.
  int load(const std::vector<TagEstimate>& tags);
  bool resetTag(const std::string& epc);
  void resetAll();
  const TagMapperStats& stats() const { return stats_; }
  std::size_t tagCount();
  std::size_t particleMemoryBytes();
  double lastStamp() const { return last_stamp_; }
  // Messages about collapsed and re-expanded tags since the last call.
  std::vector<std::string> takeEvents();
  // EPCs of the tags found moved (and re-mapped) since they were created or loaded, sorted.
  const std::set<std::string>& movedTags() const { return moved_tags_; }

 private:
  struct Work {
    std::string epc;
    std::vector<DetectionInput> detections;
    std::vector<MissInput> misses;
    std::vector<PhasePairInput> phase_pairs;
    double first_stamp = 0.0, last_stamp = 0.0;  // of this round's detections of the tag
    double round_stamp = 0.0;
  };
  struct SeenTimes {
    double first = TagEstimate::kNotSeen, last = TagEstimate::kNotSeen;
  };
  struct Partition {
    std::unordered_map<std::string, std::unique_ptr<TagFilter>> tags;
    std::unordered_map<std::string, SeenTimes> seen;  // the same keys as `tags` once detected
    std::vector<Work> queue;
    std::unique_ptr<KldSampler> kld;
    TagMapperStats stats;  // this partition's share, merged at flush
    std::vector<std::string> events;
    std::vector<std::string> moved;
    double next_dormancy_check = -1.0;  // stamp (s); < 0: at the next work item
  };
  const CellLikelihoodTable* tableFor(const std::string& frame) const;
  bool usesAntenna(const std::string& frame) const;  // in `antennas` (or that list is empty)
  int partitionOf(const std::string& epc) const;
  void runPartition(Partition& p);
  // Thins the partition's clouds not detected since `now - dormant_after`. Checked at multiples of
  // dormant_after in stamp time, before the first work item at or past each and at every flush (the newest
  // round's stamp), so that a tag's own updates and thinnings come in the same order whatever the
  // partitioning, threads, shards or batch size.
  void thinDormant(Partition& p, double now);
  void checkDormancy(Partition& p, double stamp);
  TagFilter& filterFor(Partition& p, const std::string& epc);

  TagMapperParams params_;
  std::shared_ptr<const TagFilterParams> filter_params_;  // of the filters created from now on
  std::shared_ptr<CellLikelihoodTable> default_table_;
  std::map<std::string, std::shared_ptr<CellLikelihoodTable>> antenna_tables_;
  std::vector<Partition> partitions_;
  int queued_rounds_ = 0;
  // Only with min_update_distance > 0: per tag, the antenna frames and positions of their last update.
  bool farEnough(const std::string& epc, const std::string& frame, const Eigen::Vector3d& position);
  std::unordered_map<std::string, std::vector<std::pair<std::string, Eigen::Vector3d>>> last_update_;
  // Decorrelated update: the weight of this round's reads of (epc, frame) at `pose`; remembers the pose.
  double decorrelationWeight(const std::string& epc, const std::string& frame, const Eigen::Isometry3d& pose);
  std::unordered_map<std::string, std::vector<std::pair<std::string, Eigen::Isometry3d>>> last_pose_;
  // Per antenna frame: its pose in the current and in the previous round it was used in.
  struct AntennaTrack {
    long long round = -1;
    bool has_previous = false;
    Eigen::Isometry3d current = Eigen::Isometry3d::Identity(), previous = Eigen::Isometry3d::Identity();
  };
  std::map<std::string, AntennaTrack> antenna_tracks_;
  // Moves every antenna's track to this round from all of the round's reads, this shard's tags or not, so
  // that the decorrelation weights of a tag do not depend on which other tags the mapper keeps: N shards
  // then compute, tag for tag, the single mapper's weights (their union is the single mapper's map).
  void updateAntennaTracks(const rfid_sensor_model::InventoryRound& round, const PoseLookup& poses);
  void moveTrack(const std::string& frame, const Eigen::Isometry3d& pose);
  std::unordered_map<std::string, PhaseTrack> phase_tracks_;  // per EPC (phase modes)
  PhasePairObserver phase_observer_;
  bool usesPhase() const { return params_.observation != ObservationModel::kRss; }
  double stretchFraction(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to) const;
  TagMapperStats stats_;
  std::vector<std::string> events_;
  std::set<std::string> moved_tags_;
  double last_stamp_ = -1.0;
};

}  // namespace rfid_tag_mapper
