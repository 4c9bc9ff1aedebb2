// astar_test: the six UMich botlab A* tests (data/botlab_astar/) with the real pass rules,
// a pass/fail line per case and the timing statistics of the report's Fig. 8. Exits 1 if any case
// fails, 2 on unreadable input.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/map_file.hpp"
#include "common/params.hpp"
#include "common/run_main.hpp"
#include "planning/astar.hpp"
#include "planning/astar_cases.hpp"

using namespace botlab;
using namespace botlab::planning;

namespace {

struct Test {
  std::string name;  // as in the course's astar_test
  std::string file;  // basename in botlab_astar/
};

void print_block(const char* title, const std::vector<std::pair<std::string, TimingStats>>& rows) {
  std::printf("%s\n", title);
  for (const auto& [name, s] : rows) {
    if (s.count == 0) {
      std::printf("%s :: (us)\tno attempts\n", name.c_str());
      continue;
    }
    std::printf("%s :: (us)\n", name.c_str());
    std::printf("\tMin :\t%.1f\n\tMean :\t%.1f\n\tMax :\t%.1f\n\tMedian :\t%.1f\n\tStd dev :\t%.1f\n", s.min, s.mean,
                s.max, s.median, s.stddev);
  }
}

}  // namespace

int main(int argc, char** argv) {
  botlab::cli::App app{"Runs the botlab A* test cases and prints Fig. 8's timing statistics"};
  std::string data_dir = std::string(BOTLAB_DEFAULT_DATA_DIR) + "/botlab_astar";
  double robot_radius = 0.1;
  int repeats = 5;
  std::vector<std::string> only;
  bool verbose = false;
  SearchParams params;
  app.add_option("--data-dir", data_dir, "directory with <name>.map and <name>_poses.txt");
  app.add_option("--robot-radius", robot_radius, "m, for the pass rule (clearance of every pose)");
  app.add_option("--repeat", repeats, "plans per case; the median time counts")->check(botlab::cli::PositiveNumber);
  app.add_option("--only", only, "run only these tests (convex, empty, filled, maze, narrow, wide)");
  app.add_flag("-v,--verbose", verbose, "print each path");
  params::Binder binder(app);
  binder.bind("planning", params);
  if (auto exit_code = app.parse(argc, argv)) return *exit_code;
  if (auto exit_code = apply_config(binder, "astar_test")) return *exit_code;

  const std::vector<Test> tests = {{"test_convex_grid", "convex"},
                                   {"test_empty_grid", "empty"},
                                   {"test_filled_grid", "filled"},
                                   {"test_maze_grid", "maze"},
                                   {"test_narrow_constriction_grid", "narrow"},
                                   {"test_wide_constriction_grid", "wide"}};
  std::vector<std::pair<std::string, TimingStats>> success_rows, failure_rows;
  int total = 0, passed = 0;
  AStarPlanner planner(params);
  for (const Test& t : tests) {
    if (!only.empty() && std::find(only.begin(), only.end(), t.file) == only.end()) {
      continue;
    }
    OccupancyGrid map;
    std::vector<AStarCase> cases;
    try {
      map = load_map_file(data_dir + "/" + t.file + ".map");
      cases = load_astar_cases(data_dir + "/" + t.file + "_poses.txt");
    } catch (const std::exception& e) {
      spdlog::error("astar_test: {}", e.what());
      return 2;
    }
    planner.set_map(map);
    std::vector<double> ok_times, fail_times;
    std::printf("%s: %zu cases\n", t.name.c_str(), cases.size());
    for (size_t i = 0; i < cases.size(); ++i) {
      const AStarCase& c = cases[i];
      const AStarCaseResult r = run_astar_case(planner, map, c, robot_radius, repeats);
      (r.path_found ? ok_times : fail_times).push_back(r.micros);
      ++total;
      passed += r.passed ? 1 : 0;
      std::printf("  case %zu (%.2f, %.2f) -> (%.2f, %.2f) should_exist=%d: %s, %s (%zu poses, %lld expansions, "
                  "%.0f us)%s%s\n",
                  i, c.start.x, c.start.y, c.goal.x, c.goal.y, c.should_exist ? 1 : 0,
                  r.path_found ? "path found" : "no path", r.passed ? "PASSED" : "FAILED", r.plan.path.size(),
                  static_cast<long long>(r.plan.expansions), r.micros, r.detail.empty() ? "" : ": ",
                  r.detail.c_str());
      if (verbose) {
        for (const Pose2D& p : r.plan.path) {
          std::printf("      (%.3f, %.3f, %.3f)\n", p.x, p.y, p.theta);
        }
      }
    }
    success_rows.emplace_back(t.name, timing_stats(ok_times));
    failure_rows.emplace_back(t.name, timing_stats(fail_times));
  }
  std::printf("\n");
  print_block("Timing information for successful planning attempts:", success_rows);
  std::printf("\n");
  print_block("Timing information for failed planning attempts:", failure_rows);
  std::printf("\n%d of %d cases passed\n", passed, total);
  return passed == total && total > 0 ? 0 : 1;
}
