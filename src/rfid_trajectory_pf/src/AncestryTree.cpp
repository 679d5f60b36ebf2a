#include "rfid_trajectory_pf/AncestryTree.h"

#include <algorithm>
#include <stdexcept>

namespace rfid_trajectory_pf {

AncestryTree::NodeId AncestryTree::allocate() {
  NodeId id;
  if (!free_.empty()) {
    id = free_.back();
    free_.pop_back();
    nodes_[id] = Node{};
  } else {
    if (nodes_.size() >= kNoNode) throw std::length_error("AncestryTree: node pool exhausted");
    id = static_cast<NodeId>(nodes_.size());
    nodes_.emplace_back();
  }
  ++live_;
  return id;
}

AncestryTree::NodeId AncestryTree::createRoot(const Pose2& pose) {
  const NodeId id = allocate();
  Node& n = nodes_[id];
  n.pose = pose;
  n.refs = 1;
  n.jump = id;
  n.jump_depth = 0;
  return id;
}

AncestryTree::NodeId AncestryTree::createChild(NodeId parent, const Pose2& pose) {
  const NodeId id = allocate();  // may reallocate nodes_: take references afterwards
  Node& p = nodes_[parent];
  ++p.refs;
  Node& n = nodes_[id];
  n.pose = pose;
  n.parent = parent;
  n.depth = p.depth + 1;
  n.refs = 1;
  // Skew-binary jumps: if the parent's jump and its jump's jump span equal depths, skip both.
  const NodeId j1 = p.jump;
  const NodeId j2 = nodes_[j1].jump;
  n.jump = (p.depth - nodes_[j1].depth == nodes_[j1].depth - nodes_[j2].depth) ? j2 : parent;
  n.jump_depth = nodes_[n.jump].depth;
  return id;
}

void AncestryTree::retain(NodeId node) { ++nodes_[node].refs; }

void AncestryTree::release(NodeId node) {
  while (node != kNoNode) node = dropReference(node);
}

void AncestryTree::releaseAll(const std::vector<NodeId>& nodes) {
  pending_.assign(nodes.begin(), nodes.end());
  while (!pending_.empty()) {
    std::size_t kept = 0;
    const std::size_t count = pending_.size();
    for (std::size_t i = 0; i < count; ++i) {
      // The node eight ahead is requested now, so its miss is under way by the time it is needed.
      if (i + 8 < count) __builtin_prefetch(&nodes_[pending_[i + 8]]);
      const NodeId parent = dropReference(pending_[i]);
      if (parent != kNoNode) pending_[kept++] = parent;
    }
    pending_.resize(kept);
  }
}

AncestryTree::NodeId AncestryTree::ancestorAt(NodeId node, std::uint32_t depth) const {
  if (depth > nodes_[node].depth) throw std::out_of_range("AncestryTree::ancestorAt: depth below node");
  while (nodes_[node].depth > depth) {
    const Node& n = nodes_[node];
    node = n.jump_depth >= depth ? n.jump : n.parent;
  }
  return node;
}

void AncestryTree::ancestorsAt(const std::vector<NodeId>& leaves, std::uint32_t depth,
                               std::vector<NodeId>& out) const {
  out = leaves;
  const std::size_t n = out.size();
  for (const NodeId leaf : leaves)
    if (depth > nodes_[leaf].depth) throw std::out_of_range("AncestryTree::ancestorsAt: depth below node");
  // One step for every particle per pass: the loads of one pass do not depend on each other.
  bool moved = true;
  while (moved) {
    moved = false;
    for (std::size_t i = 0; i < n; ++i) {
      const Node& node = nodes_[out[i]];
      if (node.depth > depth) {
        out[i] = node.jump_depth >= depth ? node.jump : node.parent;
        moved = true;
      }
    }
  }
}

std::vector<Pose2> AncestryTree::path(NodeId node) const {
  std::vector<Pose2> poses(nodes_[node].depth + 1);
  for (std::size_t i = poses.size(); i-- > 0;) {
    poses[i] = nodes_[node].pose;
    node = nodes_[node].parent;
  }
  return poses;
}

std::size_t AncestryTree::bytesAllocated() const {
  return nodes_.capacity() * sizeof(Node) + free_.capacity() * sizeof(NodeId);
}

void AncestryTree::clear() {
  nodes_.clear();
  free_.clear();
  live_ = 0;
}

}  // namespace rfid_trajectory_pf
