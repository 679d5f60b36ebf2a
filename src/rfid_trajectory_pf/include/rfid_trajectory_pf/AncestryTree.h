// The particles' trajectories as one shared tree of pose nodes (Vorst & Zell keep X_0:t per particle).
// Each node points to its parent; a particle holds only its newest node, so resampling copies an index,
// never a path, and a branch that no particle descends from any more is freed at once (intrusive
// reference counts in a node pool with a free list). Memory is the number of distinct poses alive, not
// N × t: after resampling the lineages coalesce into one trunk.
//
// The correction step needs x_j of every particle, the ancestor at depth j of its newest node. Each node
// also carries a jump pointer (Myers' skew-binary scheme), so that this level-ancestor query takes
// O(log(t - j)) steps instead of t - j. A node also stores its jump target's depth, so each step reads one
// node only, and the batch query advances all particles one step at a time: their loads are independent,
// so the memory system overlaps the cache misses instead of paying them one after another.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "rfid_core/Pose2.h"

namespace rfid_trajectory_pf {

using rfid_core::Pose2;
using rfid_core::wrapAngle;

class AncestryTree {
 public:
  using NodeId = std::uint32_t;
  static constexpr NodeId kNoNode = 0xFFFFFFFFu;

  // A root (depth 0) holding one reference for the caller.
  NodeId createRoot(const Pose2& pose);
  // A child of `parent` holding one reference for the caller; the child references its parent.
  NodeId createChild(NodeId parent, const Pose2& pose);
  void retain(NodeId node);
  // Drops one reference; a node without references is freed, and so, in turn, are its ancestors that
  // no longer have descendants.
  void release(NodeId node);
  // release() of every node of `nodes`, the same end state. Resampling drops the leaves of all dead
  // lineages at once, and freeing them is a pointer chase per lineage (parent after parent, each a cache
  // miss): here the lineages advance one node per pass, so the loads of a pass overlap.
  void releaseAll(const std::vector<NodeId>& nodes);

  const Pose2& pose(NodeId node) const { return nodes_[node].pose; }
  std::uint32_t depth(NodeId node) const { return nodes_[node].depth; }
  NodeId parent(NodeId node) const { return nodes_[node].parent; }
  std::uint32_t references(NodeId node) const { return nodes_[node].refs; }

  // The ancestor of `node` at depth `depth` (<= depth(node)), O(log(depth(node) - depth)).
  NodeId ancestorAt(NodeId node, std::uint32_t depth) const;
  // ancestorAt(leaves[i], depth) for every i into `out`.
  void ancestorsAt(const std::vector<NodeId>& leaves, std::uint32_t depth, std::vector<NodeId>& out) const;
  // The poses from the root down to `node` (depth(node) + 1 entries).
  std::vector<Pose2> path(NodeId node) const;

  std::size_t liveNodes() const { return live_; }
  // Nodes allocated in the pool (live + free), i.e. the peak of liveNodes().
  std::size_t poolSize() const { return nodes_.size(); }
  std::size_t bytesAllocated() const;
  void clear();

 private:
  struct Node {
    Pose2 pose;
    NodeId parent = kNoNode;
    NodeId jump = kNoNode;
    std::uint32_t depth = 0;
    std::uint32_t jump_depth = 0;
    std::uint32_t refs = 0;
  };

  NodeId allocate();
  // Drops one reference; if it was the last, frees the node and returns its parent (whose reference the
  // node held), otherwise kNoNode.
  NodeId dropReference(NodeId node);

  std::vector<Node> nodes_;
  std::vector<NodeId> free_;
  std::vector<NodeId> pending_;  // scratch of releaseAll
  std::size_t live_ = 0;
};

// Inline: both release loops run it once per node freed, the hot part of resampling.
inline AncestryTree::NodeId AncestryTree::dropReference(NodeId node) {
  Node& n = nodes_[node];
  if (n.refs == 0) throw std::logic_error("AncestryTree: release of a free node");
  if (--n.refs > 0) return kNoNode;
  const NodeId parent = n.parent;
  n.parent = kNoNode;
  free_.push_back(node);
  --live_;
  return parent;
}

}  // namespace rfid_trajectory_pf
