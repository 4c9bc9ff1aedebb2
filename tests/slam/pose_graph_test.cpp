#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/raycast.hpp"
#include "slam/loop_closure.hpp"
#include "slam/pose_graph.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

/// A square of side 2 m driven in 8 steps; odometry-like edges whose heading is biased by
/// `bias` rad per step, so the chain alone ends far from the start.
struct Square {
  std::vector<Pose2D> truth;
  PoseGraph graph;
  explicit Square(double bias) {
    // 1 m steps, a quarter turn after every second one.
    Pose2D p{};
    for (int k = 0; k < 8; ++k) {
      truth.push_back(p);
      p = compose(p, {1.0, 0.0, (k % 2 == 1) ? std::numbers::pi / 2.0 : 0.0});
    }
    Pose2D est{};
    graph.add_node(est);
    for (int k = 1; k < 8; ++k) {
      Pose2D m = relative(truth[static_cast<size_t>(k - 1)], truth[static_cast<size_t>(k)]);
      m.theta += bias;
      est = compose(est, m);
      graph.add_node(est);
      graph.add_edge({k - 1, k, m, 0.02, 0.01, false});
    }
  }
  double error_at(int k) const {
    const Pose2D& a = graph.nodes()[static_cast<size_t>(k)];
    const Pose2D& b = truth[static_cast<size_t>(k)];
    return std::hypot(a.x - b.x, a.y - b.y);
  }
};

TEST(PoseGraph, ALoopClosureTakesOutTheDriftOfTheChain) {
  Square sq(0.05);
  const double before = sq.error_at(7);
  ASSERT_GT(before, 0.3);
  // The closure: node 7 seen from node 0 exactly where it truly is.
  sq.graph.add_edge({0, 7, relative(sq.truth[0], sq.truth[7]), 0.01, 0.005, true});
  const PoseGraphSummary s = sq.graph.optimize({});
  ASSERT_TRUE(s.usable);
  EXPECT_LT(s.final_cost, s.initial_cost);
  EXPECT_GT(s.max_shift, 0.2);
  // The closure is robust (Huber, linear beyond 1 sigma): a 0.38 m disagreement is taken out
  // in part by one closure, as far as the chain's 0.01 rad sigmas give way.
  EXPECT_LT(sq.error_at(7), 0.4 * before);
  for (int k = 0; k < 8; ++k) EXPECT_LT(sq.error_at(k), 0.25) << "node " << k;
  EXPECT_DOUBLE_EQ(sq.graph.nodes()[0].x, 0.0);  // the first node is held
  EXPECT_EQ(sq.graph.loop_edges(), 1u);
}

TEST(PoseGraph, AWrongClosureBendsTheGraphLessThanARightOneMovesIt) {
  // An exact chain and a closure that says node 7 lies 3 m from where it is: the Huber loss keeps
  // the damage bounded; the same edge without it (as a chain edge) drags the graph much farther.
  auto run = [](bool robust) {
    Square sq(0.0);
    Pose2D wrong = relative(sq.truth[0], sq.truth[7]);
    wrong.x += 3.0;
    sq.graph.add_edge({0, 7, wrong, 0.03, 0.01, robust});
    EXPECT_TRUE(sq.graph.optimize({}).usable);
    double worst = 0.0;
    for (int k = 0; k < 8; ++k) worst = std::max(worst, sq.error_at(k));
    return worst;
  };
  const double robust = run(true), plain = run(false);
  EXPECT_LT(robust, 0.5 * plain);
  EXPECT_GT(plain, 0.5);
}

TEST(PoseGraph, RefusesEdgesBetweenMissingNodesAndBadSigmas) {
  PoseGraph g;
  g.add_node({});
  g.add_node({1.0, 0.0, 0.0});
  EXPECT_THROW(g.add_edge({0, 2, {}, 0.1, 0.1, false}), std::out_of_range);
  EXPECT_THROW(g.add_edge({1, 1, {}, 0.1, 0.1, false}), std::out_of_range);
  EXPECT_THROW(g.add_edge({0, 1, {}, 0.0, 0.1, false}), std::invalid_argument);
  EXPECT_THROW(g.add_edge({0, 1, {}, 0.1, std::nan(""), false}), std::invalid_argument);
  EXPECT_TRUE(g.edges().empty());
  EXPECT_FALSE(g.optimize({}).usable);  // nothing to optimise
  EXPECT_DOUBLE_EQ(g.nodes()[1].x, 1.0);
}

// The scan graph on the synthetic room: the stadium loop driven 1.4 times, the front end's poses
// drifting in heading. With the chain edges held to the front end's motion (no chain search) only
// a loop closure can take the drift out.
struct LoopDrive {
  OccupancyGrid world = testing::make_world(0.05);
  std::vector<Pose2D> truth, front;
  std::vector<std::vector<AdjustedRay>> rays;  // world, as mapped at the front end's pose
  LoopDrive() {
    Pose2D f{};
    const double speed = 0.3, step = 0.25 / speed;  // a node every 0.25 m
    for (double t = 0.0; t <= 17.5 / speed; t += step) {
      const Pose2D p = testing::trajectory_pose(t, speed);
      if (!truth.empty()) {
        Pose2D m = relative(truth.back(), p);
        m.theta += 0.005;  // 0.02 rad per metre of heading drift
        f = compose(f, m);
      } else {
        f = p;
      }
      truth.push_back(p);
      front.push_back(f);
      std::vector<AdjustedRay> r;
      for (int i = 0; i < 360; ++i) {
        const double a = -std::numbers::pi + 2.0 * std::numbers::pi * i / 360.0;
        const RayHit hit = cast_ray(world, p.x, p.y, p.theta + a, 8.0);
        if (!hit.hit) continue;
        const Pose2D e = compose(f, {hit.range * std::cos(a), hit.range * std::sin(a), 0.0});
        r.push_back({{f.x, f.y}, {e.x, e.y}, true});
      }
      rays.push_back(std::move(r));
    }
  }
  double final_error(const std::vector<Pose2D>& poses) const {
    return std::hypot(poses.back().x - truth.back().x, poses.back().y - truth.back().y);
  }
};

PoseGraphParams held_chain() {
  PoseGraphParams p;
  p.enabled = true;
  p.chain_window_xy = 0.0;
  p.chain_window_theta = 0.0;
  p.loop_min_path = 8.0;
  return p;
}

TEST(ScanGraph, ClosesTheLoopOfADriftingDriveAndMovesItsNodesToTheTruth) {
  const LoopDrive d;
  ScanMatcherConfig m;
  m.refine_iterations = 0;  // chain edges = the front end's motion
  ScanGraph g(held_chain(), m, 0.05, 10);
  bool redraw = false;
  for (size_t k = 0; k < d.front.size(); ++k) redraw = g.add_node(static_cast<int64_t>(k), d.front[k], d.rays[k]) || redraw;
  const double before = d.final_error(d.front);
  ASSERT_GT(before, 0.3);
  EXPECT_GT(g.counters().loop_closures, 0);
  EXPECT_TRUE(redraw);
  const double after = d.final_error(g.graph().nodes());
  std::cout << "drift at the end " << before << " m, after the closures " << after << " m, "
            << g.counters().loop_closures << " closures\n";
  EXPECT_LT(after, 0.25 * before);
  // The nodes keep their rays: the newest node's rays are drawn from its optimised pose.
  std::vector<AdjustedRay> out;
  g.rays_in_world(g.size() - 1, out);
  ASSERT_EQ(out.size(), d.rays.back().size());
  const Pose2D& p = g.graph().nodes().back();
  EXPECT_NEAR(out.front().origin.x, p.x, 1e-9);
  EXPECT_NEAR(out.front().origin.y, p.y, 1e-9);
  EXPECT_EQ(g.trajectory().size(), d.front.size());
}

TEST(ScanGraph, WithoutLoopSearchesTheDriftStays) {
  const LoopDrive d;
  ScanMatcherConfig m;
  m.refine_iterations = 0;
  PoseGraphParams p = held_chain();
  p.loop_every = 0;
  ScanGraph g(p, m, 0.05, 10);
  for (size_t k = 0; k < d.front.size(); ++k) EXPECT_FALSE(g.add_node(static_cast<int64_t>(k), d.front[k], d.rays[k]));
  EXPECT_EQ(g.counters().loop_closures, 0);
  EXPECT_NEAR(d.final_error(g.graph().nodes()), d.final_error(d.front), 1e-6);
}

TEST(ScanGraph, TheChainMatchTakesOutTheFrontEndsStepErrors) {
  const LoopDrive d;
  PoseGraphParams p;
  p.enabled = true;
  p.loop_every = 0;
  ScanGraph g(p, ScanMatcherConfig{}, 0.05, 10);
  for (size_t k = 0; k < d.front.size(); ++k) g.add_node(static_cast<int64_t>(k), d.front[k], d.rays[k]);
  EXPECT_GT(g.counters().chain_matched, static_cast<int64_t>(d.front.size()) * 9 / 10);
  // 0.005 rad a step: the chain sees the scans' true motion and keeps the heading.
  EXPECT_LT(std::abs(angle_diff(g.graph().nodes().back().theta, d.truth.back().theta)),
            0.3 * std::abs(angle_diff(d.front.back().theta, d.truth.back().theta)));
}

}  // namespace
}  // namespace botlab::slam
