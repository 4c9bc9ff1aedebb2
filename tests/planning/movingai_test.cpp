// Every problem of every Moving AI scenario file in data/movingai/ must come out optimal.
// The unit label covers all maps but AcrosstheCape (768x768, ~40 s in Release), which runs in
// movingai_large_test under the integration label.
#include <gtest/gtest.h>

#include <filesystem>

#include "planning/movingai.hpp"

using namespace botlab::planning;

namespace {

const std::string kDir = std::string(BOTLAB_DATA_DIR) + "/movingai";

struct Scenario {
  std::string map, scen;
};

std::vector<Scenario> scenarios(bool large) {
  std::vector<Scenario> out;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    const std::string path = entry.path().string();
    if (entry.path().extension() != ".scen") {
      continue;
    }
    // X.map.scen or X-random-1.scen -> X.map
    std::string stem = entry.path().filename().string();
    stem = stem.substr(0, stem.size() - 5);
    if (stem.size() > 4 && stem.ends_with(".map")) {
      stem = stem.substr(0, stem.size() - 4);
    } else if (const auto pos = stem.rfind("-random-"); pos != std::string::npos) {
      stem = stem.substr(0, pos);
    }
    const bool is_large = stem == "AcrosstheCape";
    if (is_large == large) {
      out.push_back({kDir + "/" + stem + ".map", path});
    }
  }
  return out;
}

void expect_all_optimal(const std::vector<Scenario>& list, MovingAiAlgorithm algorithm = MovingAiAlgorithm::kAStar) {
  for (const Scenario& s : list) {
    const MovingAiMap map = load_movingai_map(s.map);
    const std::vector<MovingAiProblem> problems = load_movingai_scenario(s.scen);
    ASSERT_FALSE(problems.empty()) << s.scen;
    MovingAiSolver solver(map, algorithm);
    int optimal = 0;
    for (const MovingAiProblem& p : problems) {
      const MovingAiSolution sol = solver.solve(p);
      double rel = 0;
      const bool ok = is_optimal(p, sol, &rel);
      optimal += ok ? 1 : 0;
      EXPECT_TRUE(ok) << s.scen << " problem " << p.id << ": found " << sol.found << " length " << sol.length
                      << " optimal " << p.optimal_length;
    }
    std::printf("%s: %d/%zu optimal\n", s.scen.c_str(), optimal, problems.size());
  }
}

}  // namespace

#ifndef BOTLAB_MOVINGAI_LARGE
TEST(MovingAi, AllSmallAndMediumScenariosAreOptimal) {
  const auto list = scenarios(false);
  EXPECT_EQ(list.size(), 7u);
  expect_all_optimal(list);
}

TEST(MovingAi, JumpPointSearchIsOptimalOnAllSmallAndMediumScenarios) {
  const auto list = scenarios(false);
  EXPECT_EQ(list.size(), 7u);
  expect_all_optimal(list, MovingAiAlgorithm::kJumpPoint);
}

TEST(MovingAi, MalformedMapsAreClearErrors) {
  const std::string ok = "type octile\nheight 2\nwidth 3\nmap\n.@.\nG.T\n";
  const MovingAiMap m = parse_movingai_map(ok);
  EXPECT_EQ(m.width, 3);
  EXPECT_TRUE(m.is_passable(0, 0));
  EXPECT_FALSE(m.is_passable(1, 0));
  EXPECT_TRUE(m.is_passable(0, 1));
  EXPECT_FALSE(m.is_passable(2, 1));
  EXPECT_FALSE(m.is_passable(-1, 0));
  for (const std::string& bad : {
           std::string(""),
           std::string("type octile\nheight 2\nwidth 3\n"),                 // no "map"
           std::string("type octile\nheight 2\nwidth 3\nmap\n...\n"),        // too few rows
           std::string("type octile\nheight 2\nwidth 3\nmap\n...\n....\n"),  // row too long
           std::string("type octile\nheight -2\nwidth 3\nmap\n"),
           std::string("type octile\nheight 99999999\nwidth 99999999\nmap\n"),
           std::string("type tile\nheight 1\nwidth 1\nmap\n.\n"),
           std::string("type octile\nheight x\nwidth 1\nmap\n.\n"),
           std::string("type octile\nheight 1\nwidth 1\nmap\n.\n..\n"),     // extra rows
       }) {
    EXPECT_THROW(parse_movingai_map(bad), MovingAiError) << bad;
  }
  EXPECT_THROW(load_movingai_map("/nonexistent.map"), MovingAiError);
}

TEST(MovingAi, MalformedScenariosAreClearErrors) {
  const auto probs = parse_movingai_scenario("version 1\n0\tm.map\t3\t2\t0\t0\t2\t0\t2.5\n");
  ASSERT_EQ(probs.size(), 1u);
  EXPECT_EQ(probs[0].goal_x, 2);
  for (const std::string& bad : {
           std::string(""),
           std::string("0\tm.map\t3\t2\t0\t0\t2\t0\t2\n"),                // no version line
           std::string("version 1\n0\tm.map\t3\t2\t0\t0\t2\t0\n"),        // 8 fields
           std::string("version 1\n0\tm.map\t3\t2\t0\tx\t2\t0\t2\n"),     // not a number
           std::string("version 1\n0\tm.map\t3\t2\t0\t0\t2\t0\tnan\n"),
           std::string("version 1\n0\tm.map\t-3\t2\t0\t0\t2\t0\t2\n"),
       }) {
    EXPECT_THROW(parse_movingai_scenario(bad), MovingAiError) << bad;
  }
  // A problem for another map size, and start/goal off the map or blocked: errors or "not found".
  const MovingAiMap m = parse_movingai_map("type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n");
  MovingAiSolver solver(m);
  MovingAiProblem p = probs[0];
  p.map_width = 4;
  EXPECT_THROW(solver.solve(p), MovingAiError);
  EXPECT_FALSE(solver.solve(-1, 0, 2, 0).found);
  EXPECT_FALSE(solver.solve(0, 0, 5, 9).found);
  EXPECT_FALSE(solver.solve(1, 0, 2, 0).found);
  const MovingAiSolution s = solver.solve(0, 0, 2, 0);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.length, 4.0, 1e-12);  // around the block, no corner cutting: 1 + 1 + 1 + 1
}

TEST(MovingAi, OptimalityRule) {
  MovingAiProblem p;
  p.start_x = 0, p.goal_x = 5;
  MovingAiSolution s;
  s.found = true;
  p.optimal_length = 66.69848480, s.length = 66.698484801;
  EXPECT_TRUE(is_optimal(p, s));
  s.length = 66.6986;
  EXPECT_FALSE(is_optimal(p, s));
  p.optimal_length = 413.764, s.length = 413.76450199;  // printed with 6 significant digits
  EXPECT_TRUE(is_optimal(p, s));
  s.length = 413.766;
  EXPECT_FALSE(is_optimal(p, s));
  p.optimal_length = 0.0;  // old files: no path
  EXPECT_FALSE(is_optimal(p, s));
  s.found = false;
  EXPECT_TRUE(is_optimal(p, s));
}
#else
TEST(MovingAiLarge, AcrosstheCapeIsOptimal) {
  const auto list = scenarios(true);
  ASSERT_EQ(list.size(), 1u);
  expect_all_optimal(list);
}

TEST(MovingAiLarge, AcrosstheCapeIsOptimalWithJumpPointSearch) {
  const auto list = scenarios(true);
  ASSERT_EQ(list.size(), 1u);
  expect_all_optimal(list, MovingAiAlgorithm::kJumpPoint);
}
#endif
