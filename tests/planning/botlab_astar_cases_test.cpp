// The six UMich botlab A* tests (data/botlab_astar/) with the real pass rules: all pass.
#include <gtest/gtest.h>

#include "common/map_file.hpp"
#include "planning/astar.hpp"
#include "planning/astar_cases.hpp"

using namespace botlab;
using namespace botlab::planning;

class BotlabAStarCases : public ::testing::TestWithParam<std::string> {};

TEST_P(BotlabAStarCases, AllCasesPass) {
  const std::string dir = std::string(BOTLAB_DATA_DIR) + "/botlab_astar/";
  const OccupancyGrid map = load_map_file(dir + GetParam() + ".map");
  const std::vector<AStarCase> cases = load_astar_cases(dir + GetParam() + "_poses.txt");
  ASSERT_FALSE(cases.empty());
  AStarPlanner planner;  // the defaults are the course's: 0.1 m radius, 1.0 m, exponent 1
  planner.set_map(map);
  int found = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const AStarCaseResult r = run_astar_case(planner, map, cases[i], 0.1);
    EXPECT_TRUE(r.passed) << GetParam() << " case " << i << ": " << r.detail;
    found += r.path_found ? 1 : 0;
    if (!r.path_found) {
      EXPECT_EQ(r.plan.path.size(), 1u);  // a failed plan is just the start pose
    }
  }
  std::printf("%s: %d of %zu cases have a path\n", GetParam().c_str(), found, cases.size());
}

INSTANTIATE_TEST_SUITE_P(Six, BotlabAStarCases,
                         ::testing::Values("convex", "empty", "filled", "maze", "narrow", "wide"));

TEST(BotlabAStarCases, AWrongExpectationIsReportedAsAFailure) {
  // The pass rule can fail: demand a path through the narrow constriction that is too narrow.
  const std::string dir = std::string(BOTLAB_DATA_DIR) + "/botlab_astar/";
  const OccupancyGrid map = load_map_file(dir + "narrow.map");
  AStarPlanner planner;
  planner.set_map(map);
  const AStarCaseResult r = run_astar_case(planner, map, AStarCase{{0, -5, 0}, {0, 5, 0}, true}, 0.1);
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.path_found);
}
