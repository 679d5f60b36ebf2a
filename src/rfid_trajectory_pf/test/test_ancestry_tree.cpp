#include <gtest/gtest.h>

#include <random>

#include "rfid_trajectory_pf/AncestryTree.h"

using rfid_trajectory_pf::AncestryTree;
using rfid_core::Pose2;
using rfid_core::wrapAngle;

namespace {
AncestryTree::NodeId naiveAncestor(const AncestryTree& tree, AncestryTree::NodeId n, std::uint32_t depth) {
  while (tree.depth(n) > depth) n = tree.parent(n);
  return n;
}
}  // namespace

TEST(AncestryTree, ChainPathAndDepths) {
  AncestryTree tree;
  auto node = tree.createRoot({0, 0, 0});
  for (int i = 1; i <= 5; ++i) {
    const auto child = tree.createChild(node, {double(i), 2.0 * i, 0.1 * i});
    tree.release(node);  // only the child references it now
    node = child;
  }
  EXPECT_EQ(tree.depth(node), 5u);
  EXPECT_EQ(tree.liveNodes(), 6u);
  const auto path = tree.path(node);
  ASSERT_EQ(path.size(), 6u);
  for (int i = 0; i <= 5; ++i) {
    EXPECT_DOUBLE_EQ(path[i].x, i);
    EXPECT_DOUBLE_EQ(path[i].y, 2.0 * i);
  }
  tree.release(node);
  EXPECT_EQ(tree.liveNodes(), 0u);
}

TEST(AncestryTree, ResamplingFreesDeadBranchesAndKeepsPaths) {
  // 4 particles, 100 steps each on their own branch (particle i moves by i+1 m per step).
  AncestryTree tree;
  const auto root = tree.createRoot({0, 0, 0});
  std::vector<AncestryTree::NodeId> leaves(4, root);
  for (int i = 1; i < 4; ++i) tree.retain(root);
  for (int t = 1; t <= 100; ++t)
    for (int i = 0; i < 4; ++i) {
      const auto child = tree.createChild(leaves[i], {t * (i + 1.0), 0, 0});
      tree.release(leaves[i]);
      leaves[i] = child;
    }
  EXPECT_EQ(tree.liveNodes(), 1u + 4u * 100u);
  // Resample: particles 0 and 1 become copies of particle 2, 3 stays. Copy pointers, release old.
  std::vector<AncestryTree::NodeId> resampled = {leaves[2], leaves[2], leaves[2], leaves[3]};
  for (auto n : resampled) tree.retain(n);
  for (auto n : leaves) tree.release(n);
  leaves = resampled;
  EXPECT_EQ(tree.liveNodes(), 1u + 2u * 100u);  // branches of particles 0 and 1 freed entirely
  EXPECT_EQ(tree.references(leaves[0]), 3u);
  for (int i = 0; i < 3; ++i) {
    const auto path = tree.path(leaves[i]);
    ASSERT_EQ(path.size(), 101u);
    EXPECT_DOUBLE_EQ(path[50].x, 50 * 3.0);  // particle 2's history
  }
  EXPECT_DOUBLE_EQ(tree.path(leaves[3])[100].x, 400.0);
  // The next prediction gives each copy its own child: 4 new nodes, nothing copied.
  for (int i = 0; i < 4; ++i) {
    const auto child = tree.createChild(leaves[i], {-1.0 * i, 0, 0});
    tree.release(leaves[i]);
    leaves[i] = child;
  }
  EXPECT_EQ(tree.liveNodes(), 1u + 2u * 100u + 4u);
  EXPECT_DOUBLE_EQ(tree.path(leaves[1])[100].x, 300.0);
  EXPECT_DOUBLE_EQ(tree.path(leaves[1])[101].x, -1.0);
  // Now all but particle 3 die: only one branch (plus the shared root) remains.
  const std::size_t pool_before = tree.poolSize();
  for (int i = 0; i < 3; ++i) {
    tree.retain(leaves[3]);
    tree.release(leaves[i]);
    leaves[i] = leaves[3];
  }
  EXPECT_EQ(tree.liveNodes(), 102u);
  // Freed nodes are reused: growing again does not enlarge the pool.
  for (int t = 0; t < 50; ++t)
    for (int i = 0; i < 4; ++i) {
      const auto child = tree.createChild(leaves[i], {0, 0, 0});
      tree.release(leaves[i]);
      leaves[i] = child;
    }
  EXPECT_EQ(tree.poolSize(), pool_before);
  for (auto n : leaves) tree.release(n);
  EXPECT_EQ(tree.liveNodes(), 0u);
}

// Two identical trees grown with random resampling; one frees the dead lineages leaf by leaf, the other
// all at once. Both must end with the same live nodes (ids, reference counts, parents).
TEST(AncestryTree, ReleaseAllEqualsReleasingOneByOne) {
  AncestryTree one, all;
  const int n = 50;
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<AncestryTree::NodeId> a(n, one.createRoot({})), b(n, all.createRoot({}));
  for (int i = 1; i < n; ++i) one.retain(a[0]), all.retain(b[0]);
  std::size_t freed_by_batches = 0;
  for (int t = 1; t <= 300; ++t) {
    for (int i = 0; i < n; ++i) {
      const Pose2 p{double(t), double(i), 0.0};
      auto ca = one.createChild(a[i], p), cb = all.createChild(b[i], p);
      one.release(a[i]), all.release(b[i]);
      a[i] = ca, b[i] = cb;
    }
    if (t % 7 != 0) continue;
    // Resample towards few ancestors (a few survive), as after a strong correction.
    std::vector<int> src(n);
    const int survivors = 1 + pick(rng) % 4;
    for (auto& s : src) s = pick(rng) % survivors;
    std::vector<AncestryTree::NodeId> na(n), nb(n);
    for (int i = 0; i < n; ++i) one.retain(na[i] = a[src[i]]), all.retain(nb[i] = b[src[i]]);
    const std::size_t live_before = all.liveNodes();
    for (auto x : a) one.release(x);
    all.releaseAll(b);
    freed_by_batches += live_before - all.liveNodes();
    a.swap(na), b.swap(nb);
    ASSERT_EQ(one.liveNodes(), all.liveNodes()) << "t = " << t;
  }
  EXPECT_GT(freed_by_batches, 5000u);  // the batches freed long dead lineages, not just leaves
  // The survivors' paths must agree pose by pose (y holds the particle that made each node).
  for (int i = 0; i < n; ++i) {
    const auto pa = one.path(a[i]), pb = all.path(b[i]);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t k = 0; k < pa.size(); ++k) EXPECT_EQ(pa[k].y, pb[k].y);
    EXPECT_EQ(one.references(a[i]), all.references(b[i]));
  }
  all.releaseAll(b);
  EXPECT_EQ(all.liveNodes(), 0u);
  EXPECT_THROW(all.releaseAll({b[0]}), std::logic_error);  // a node freed twice
}

TEST(AncestryTree, ReleasingAFreeNodeThrows) {
  AncestryTree tree;
  const auto root = tree.createRoot({});
  tree.release(root);
  EXPECT_THROW(tree.release(root), std::logic_error);
}

TEST(AncestryTree, LevelAncestorQueriesMatchParentWalk) {
  // A random tree: 16 particles, 3000 steps, random resampling every few steps.
  std::mt19937 rng(7);
  AncestryTree tree;
  const auto root = tree.createRoot({});
  std::vector<AncestryTree::NodeId> leaves(16, root);
  for (int i = 1; i < 16; ++i) tree.retain(root);
  std::uniform_int_distribution<int> pick(0, 15);
  for (int t = 1; t <= 3000; ++t) {
    for (auto& leaf : leaves) {
      const auto child = tree.createChild(leaf, {double(t), 0, 0});
      tree.release(leaf);
      leaf = child;
    }
    if (t % 7 == 0) {
      std::vector<AncestryTree::NodeId> next(16);
      for (auto& n : next) {
        n = leaves[pick(rng) / 2];  // particles 8..15 never survive a resampling
        tree.retain(n);
      }
      for (auto n : leaves) tree.release(n);
      leaves = next;
    }
  }
  std::vector<AncestryTree::NodeId> batch;
  for (std::uint32_t depth : {0u, 1u, 2u, 100u, 1234u, 2047u, 2048u, 2999u, 3000u}) {
    tree.ancestorsAt(leaves, depth, batch);
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      const auto expected = naiveAncestor(tree, leaves[i], depth);
      EXPECT_EQ(tree.ancestorAt(leaves[i], depth), expected) << "depth " << depth;
      EXPECT_EQ(batch[i], expected) << "batch, depth " << depth;
      EXPECT_EQ(tree.depth(expected), depth);
      EXPECT_DOUBLE_EQ(tree.pose(expected).x, depth);
    }
  }
  // Coalescence keeps memory near t + N × (steps since the lineages split), far below N × t = 48,000.
  EXPECT_LT(tree.liveNodes(), 3000u + 16u * 200u);
  EXPECT_THROW(tree.ancestorAt(leaves[0], 3001), std::out_of_range);
}
