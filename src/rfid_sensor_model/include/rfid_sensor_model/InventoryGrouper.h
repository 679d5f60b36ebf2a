// Groups a stream of single reads (most reader drivers publish one message per read) into inventory rounds
// by a time window, so that the estimators get what rfid_msgs/Inventory promises: all reads of a round and
// the antennas queried in it. Windows are aligned to the first read: round n covers
// [t0 + n w, t0 + (n + 1) w) and is stamped with its end. A read older than the open window (a late
// message) joins the open round and is counted in lateReads(). Empty windows become empty rounds only with
// emit_empty_rounds: a silent window is negative information only if the reader was surely reading.
#pragma once

#include <string>
#include <vector>

#include "rfid_core/ParameterTable.h"
#include "rfid_sensor_model/InventoryRound.h"

namespace rfid_sensor_model {

struct InventoryGrouperParams {
  double window = 0.5;                    // s, in [0.001, 3600]
  std::string base_frame = "base_link";
  std::string reader = "unknown";
  std::vector<std::string> antennas{"rfid_antenna"};  // queried in every round; reads must name one
  bool emit_empty_rounds = false;
  int max_empty_rounds = 1000;            // per gap: a long pause does not flood the output
  // The grouping parameters (with the node's names: antennas is antenna_frames) and their ranges.
  void addParameters(rfid_core::ParameterTable& table);
  // Throws std::invalid_argument naming the parameter and its allowed range.
  void validate() const;
};

class InventoryGrouper {
 public:
  explicit InventoryGrouper(const InventoryGrouperParams& params);

  // Adds a read (stamp in s, antenna one of params.antennas); rounds completed by it are appended to `out`.
  // Throws std::invalid_argument on a non-finite stamp or an unknown antenna.
  void add(const TagReadData& read, std::vector<InventoryRound>& out);
  // The clock reached t without reads: closes the windows that ended at or before t.
  void advanceTo(double t, std::vector<InventoryRound>& out);
  // Closes the open round (end of the stream), stamped with its window's end.
  void flush(std::vector<InventoryRound>& out);

  long long lateReads() const { return late_; }
  long long roundsEmitted() const { return emitted_; }

 private:
  long long windowIndex(double t) const;
  void closeUpTo(long long index, std::vector<InventoryRound>& out);
  void emit(long long index, std::vector<TagReadData> reads, std::vector<InventoryRound>& out);

  InventoryGrouperParams params_;
  bool started_ = false;
  double origin_ = 0.0;
  long long current_ = 0;
  std::vector<TagReadData> open_;
  long long late_ = 0, emitted_ = 0;
};

}  // namespace rfid_sensor_model
