// The viewer page in a real browser (headless Chromium over the DevTools protocol): it renders
// the map of a replayed log, the robot marker moves, a click asks for a path, held keys drive and
// releasing them or closing the page stops, and a flood of maps does not grow memory.
#include <gtest/gtest.h>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/planner_request_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "browser.hpp"
#include "common/lcm_log.hpp"
#include "common/map_file.hpp"
#include "viewer_rig.hpp"

using namespace botlab;
using namespace botlab::testing;
using nlohmann::json;

namespace {
constexpr int kWidth = 1000, kHeight = 700;

// The viewer, and the page loaded and connected in a browser.
class ViewerPage : public ::testing::Test {
 protected:
  void start(int slot) {
    rig_ = std::make_unique<ViewerRig>(slot);
    ASSERT_TRUE(rig_->up()) << rig_->log();
    browser_ = std::make_unique<Browser>(kWidth, kHeight);
    ASSERT_TRUE(browser_->ok()) << browser_->error();
    ASSERT_TRUE(browser_->navigate(rig_->url())) << browser_->error();
    ASSERT_TRUE(browser_->wait_true("window.botlab && botlab.state.connected", 20)) << browser_->error();
  }
  void TearDown() override {
    browser_.reset();  // kills the browser's process group, removes its profile
    rig_.reset();
  }
  /// Polls a page expression while handling LCM and running `each` (e.g. publishing).
  bool page_until(const std::string& expression, double timeout_s, const std::function<void()>& each = {}) {
    return rig_->pump_until(
        [&] {
          const auto v = browser_->eval("!!(" + expression + ")");
          return v && v->is_boolean() && v->get<bool>();
        },
        timeout_s, each);
  }
  cv::Mat screenshot() {
    const auto png = browser_->screenshot_png();
    if (png.empty()) return {};
    return cv::imdecode(png, cv::IMREAD_COLOR);
  }
  std::vector<std::pair<double, double>> to_page(const std::vector<std::pair<double, double>>& world) {
    json pts = json::array();
    for (const auto& [x, y] : world) pts.push_back({x, y});
    std::string expression = "(";
    expression += pts.dump();
    expression += ").map(p => botlab.worldToPage(p[0], p[1]))";
    const auto v = browser_->eval(expression);
    std::vector<std::pair<double, double>> out;
    if (!v || !v->is_array()) return out;
    for (const auto& p : *v) out.emplace_back(p[0].get<double>(), p[1].get<double>());
    return out;
  }
  // Pixels of the robot marker's colour (SLAM pose, rgb(224, 64, 200)) around a page point.
  static int marker_pixels(const cv::Mat& img, double px, double py, int half = 6) {
    int n = 0;
    for (int y = static_cast<int>(py) - half; y <= static_cast<int>(py) + half; ++y) {
      for (int x = static_cast<int>(px) - half; x <= static_cast<int>(px) + half; ++x) {
        if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) continue;
        const auto c = img.at<cv::Vec3b>(y, x);  // BGR
        if (c[2] > 180 && c[1] < 120 && c[0] > 150) ++n;
      }
    }
    return n;
  }

  std::unique_ptr<ViewerRig> rig_;
  std::unique_ptr<Browser> browser_;
};

mbot_lcm_msgs::pose2D_t pose(double x, double y, double theta) {
  mbot_lcm_msgs::pose2D_t p{};
  p.utime = 1;
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.theta = static_cast<float>(theta);
  return p;
}
}  // namespace

TEST(ViewerBrowser, ChromiumIsInstalled) {
  // scripts/setup.sh installs chromium: the browser tests must not pass by skipping.
  EXPECT_TRUE(Browser::find_chromium().has_value()) << "chromium is missing: run scripts/setup.sh";
}

TEST_F(ViewerPage, RendersTheMapOfAReplayedLog) {
  start(10);
  if (HasFatalFailure()) return;
  const std::string dir = std::string(BOTLAB_REPO_DIR) + "/logs/";
  const OccupancyGrid truth = load_map_file(dir + "drive_maze.map");
  const auto map_msg = to_lcm(truth, 1);
  // Replay the first seconds of the log (poses and scans), with the ground-truth map as SLAM_MAP.
  LogReader log(dir + "drive_maze.log");
  std::vector<LogEvent> events;
  int poses = 0;
  while (auto e = log.next()) {
    if (e->timestamp - (events.empty() ? e->timestamp : events.front().timestamp) > 4'000'000) break;
    if (e->channel == "LIDAR" || ((e->channel == "TRUE_POSE" || e->channel == "MBOT_ODOMETRY") && (poses++ % 10 == 0))) {
      events.push_back(std::move(*e));
    }
  }
  ASSERT_GT(events.size(), 20u);
  size_t next = 0;
  ASSERT_TRUE(page_until("botlab.state.mapFrames >= 1 && botlab.state.counts.LIDAR >= 1 && botlab.state.poses.TRUE_POSE", 30,
                         [&] {
                           rig_->bus().publish("SLAM_MAP", map_msg);
                           for (int i = 0; i < 20 && next < events.size(); ++i, ++next) {
                             rig_->bus().publish_raw(events[next].channel, events[next].data.data(),
                                                     static_cast<int64_t>(events[next].data.size()));
                           }
                         }))
      << browser_->error();
  ASSERT_TRUE(page_until("!botlab.state.dirty && botlab.state.drawn.draws > 0", 10));

  // Wall cells (walls are one cell thick here) and cells well inside free space.
  std::vector<std::pair<double, double>> walls, frees;
  const auto& g = map_msg;
  auto cell = [&](int x, int y) { return g.cells[static_cast<size_t>(y * g.width + x)]; };
  for (int y = 2; y < g.height - 2; ++y) {
    for (int x = 2; x < g.width - 2; ++x) {
      const bool all_wall = cell(x, y) > 50;
      bool all_free = true;
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) all_free = all_free && cell(x + dx, y + dy) < -50;
      }
      const double wx = g.origin_x + (x + 0.5) * g.meters_per_cell, wy = g.origin_y + (y + 0.5) * g.meters_per_cell;
      if (all_wall) walls.emplace_back(wx, wy);
      if (all_free) frees.emplace_back(wx, wy);
    }
  }
  ASSERT_GT(walls.size(), 5u);
  ASSERT_GT(frees.size(), 20u);
  const cv::Mat img = screenshot();
  ASSERT_FALSE(img.empty());
  ASSERT_EQ(img.cols, kWidth);
  if (const char* keep = std::getenv("BOTLAB_VIEWER_SCREENSHOT")) cv::imwrite(keep, img);  // for the README
  // Share of the points whose pixel passes `test` (given the lowest and highest channel).
  auto fraction = [&](const std::vector<std::pair<double, double>>& world, const std::function<bool(int, int)>& test) {
    int good = 0, seen = 0;
    for (const auto& [px, py] : to_page(world)) {
      if (px < 0 || py < 0 || px >= img.cols || py >= img.rows) continue;
      ++seen;
      const auto c = img.at<cv::Vec3b>(static_cast<int>(py), static_cast<int>(px));
      if (test(std::min({c[0], c[1], c[2]}), std::max({c[0], c[1], c[2]}))) ++good;
    }
    return seen > 0.9 * static_cast<double>(world.size()) ? static_cast<double>(good) / seen : 0.0;  // all in view
  };
  // Lidar hits (red) land on some walls and rays, trails and markers cross a few free cells; the
  // map shows through almost everywhere.
  EXPECT_GT(fraction(walls, [](int, int hi) { return hi < 70; }), 0.6) << "walls are not drawn dark";
  EXPECT_GT(fraction(walls, [](int lo, int) { return lo < 90; }), 0.9) << "walls are not drawn dark (or hit)";
  EXPECT_GT(fraction(frees, [](int lo, int) { return lo > 170; }), 0.8) << "free space is not drawn light";
  const auto drawn = browser_->eval("botlab.state.map.width + 'x' + botlab.state.map.height");
  ASSERT_TRUE(drawn);
  EXPECT_EQ(drawn->get<std::string>(), std::to_string(g.width) + "x" + std::to_string(g.height));
}

TEST_F(ViewerPage, TheRobotMarkerMoves) {
  start(11);
  if (HasFatalFailure()) return;
  const auto a = pose(-1.0, 0.5, 0.0), b = pose(1.5, -0.75, 1.0);
  auto show = [&](const mbot_lcm_msgs::pose2D_t& p) {
    const std::string cond = "botlab.state.drawn.robot && Math.abs(botlab.state.drawn.robot.x - (" + std::to_string(p.x) +
                             ")) < 1e-3 && Math.abs(botlab.state.drawn.robot.y - (" + std::to_string(p.y) +
                             ")) < 1e-3 && !botlab.state.dirty";
    return page_until(cond, 20, [&] { rig_->bus().publish("SLAM_POSE", p); });
  };
  ASSERT_TRUE(show(a)) << browser_->error();
  const auto pa = to_page({{a.x, a.y}, {b.x, b.y}});
  ASSERT_EQ(pa.size(), 2u);
  cv::Mat img = screenshot();
  ASSERT_FALSE(img.empty());
  // The marker is a filled disc (radius >= 7 px: about 150 of the 169 pixels around its centre);
  // the trail it leaves is a thin line of the same colour (about 20).
  EXPECT_GT(marker_pixels(img, pa[0].first, pa[0].second), 100) << "no robot marker at the first pose";
  EXPECT_LT(marker_pixels(img, pa[1].first, pa[1].second), 40);

  ASSERT_TRUE(show(b));
  img = screenshot();
  ASSERT_FALSE(img.empty());
  EXPECT_LT(marker_pixels(img, pa[0].first, pa[0].second), 40) << "the marker stayed behind";
  EXPECT_GT(marker_pixels(img, pa[1].first, pa[1].second), 100) << "no robot marker at the second pose";
}

TEST_F(ViewerPage, AClickPublishesAPathRequest) {
  start(12);
  if (HasFatalFailure()) return;
  std::vector<mbot_lcm_msgs::planner_request_t> requests;
  rig_->bus().subscribe<mbot_lcm_msgs::planner_request_t>(
      "PATH_REQUEST", [&](const mbot_lcm_msgs::planner_request_t& r) { requests.push_back(r); });
  const auto p = to_page({{0.7, -0.4}});
  ASSERT_EQ(p.size(), 1u);
  browser_->click(p[0].first, p[0].second);
  ASSERT_TRUE(rig_->pump_until([&] { return !requests.empty(); }, 10)) << "no PATH_REQUEST on LCM";
  const auto scale = browser_->eval("botlab.state.view.scale");
  ASSERT_TRUE(scale);
  const double tol = 2.0 / scale->get<double>();  // two pixels
  EXPECT_NEAR(requests[0].goal.x, 0.7, tol);
  EXPECT_NEAR(requests[0].goal.y, -0.4, tol);
  EXPECT_EQ(requests[0].require_plan, 1);
}

TEST_F(ViewerPage, HeldKeyDrivesAndReleaseOrClosingThePageStops) {
  start(13);
  if (HasFatalFailure()) return;
  std::vector<mbot_lcm_msgs::twist2D_t> cmds;
  rig_->bus().subscribe<mbot_lcm_msgs::twist2D_t>("MBOT_VEL_CMD",
                                                  [&](const mbot_lcm_msgs::twist2D_t& t) { cmds.push_back(t); });
  auto forward_count = [&](size_t from) {
    int n = 0;
    for (size_t i = from; i < cmds.size(); ++i) n += cmds[i].vx > 0.01f ? 1 : 0;
    return n;
  };
  auto stopped_after = [&](size_t from) {
    for (size_t i = from; i < cmds.size(); ++i) {
      if (cmds[i].vx == 0 && cmds[i].wz == 0) return true;
    }
    return false;
  };
  browser_->key("keyDown", "w", "KeyW", 87);
  // Held: commands keep coming (the page repeats them so the dead man does not fire).
  ASSERT_TRUE(rig_->pump_until([&] { return forward_count(0) >= 4; }, 10)) << "holding W does not drive";
  EXPECT_FALSE(stopped_after(0));
  size_t mark = cmds.size();
  browser_->key("keyUp", "w", "KeyW", 87);
  ASSERT_TRUE(rig_->pump_until([&] { return stopped_after(mark); }, 10)) << "releasing W does not stop";

  browser_->key("keyDown", "ArrowLeft", "ArrowLeft", 37);
  ASSERT_TRUE(rig_->pump_until(
      [&] {
        for (size_t i = mark; i < cmds.size(); ++i) {
          if (cmds[i].wz > 0.01f) return true;
        }
        return false;
      },
      10))
      << "holding the left arrow does not turn";
  mark = cmds.size();
  ASSERT_TRUE(browser_->close_page());  // the key is still down
  ASSERT_TRUE(rig_->pump_until([&] { return stopped_after(mark); }, 10)) << "closing the page does not stop";
}

TEST_F(ViewerPage, AFloodOfMapUpdatesDoesNotGrowMemory) {
  start(14);
  if (HasFatalFailure()) return;
  mbot_lcm_msgs::occupancy_grid_t g{};
  g.width = 400;
  g.height = 400;
  g.origin_x = -10;
  g.origin_y = -10;
  g.meters_per_cell = 0.05f;
  g.num_cells = 400 * 400;
  g.cells.assign(400 * 400, 0);
  std::mt19937 rng(5);
  auto scribble = [&](int8_t v) {
    const int x0 = static_cast<int>(rng() % 380), y0 = static_cast<int>(rng() % 380);
    for (int y = y0; y < y0 + 20; ++y) {
      for (int x = x0; x < x0 + 20; ++x) g.cells[static_cast<size_t>(y * 400 + x)] = v;
    }
  };
  scribble(-100);
  ASSERT_TRUE(page_until("botlab.state.mapFrames >= 1", 20, [&] { rig_->bus().publish("SLAM_MAP", g); }));
  auto heap = [&]() -> double {
    browser_->call("HeapProfiler.collectGarbage");
    const auto h = browser_->call("Runtime.getHeapUsage");
    return h ? (*h)["usedSize"].get<double>() : -1.0;
  };
  auto flood = [&](int n) {
    for (int i = 0; i < n; ++i) {
      scribble(static_cast<int8_t>(i % 2 ? 100 : -100));
      rig_->bus().publish("SLAM_MAP", g);
      rig_->bus().handle_timeout(0);
    }
  };
  // Publishes a map with a marker cell until the page shows it: the page has caught up.
  auto sync = [&](int8_t marker) {
    g.cells[0] = marker;
    return page_until("botlab.state.map && botlab.state.map.cells[0] === " + std::to_string(marker), 30,
                      [&] { rig_->bus().publish("SLAM_MAP", g); });
  };
  flood(100);  // warm up: buffers and caches reach their working size
  ASSERT_TRUE(sync(55)) << "the page stopped taking maps";
  const long rss0 = rig_->rss_kb();
  const double heap0 = heap();
  ASSERT_GT(rss0, 0);
  ASSERT_GT(heap0, 0);
  flood(400);
  ASSERT_TRUE(sync(77)) << "the page did not catch up with the last map";
  const long rss1 = rig_->rss_kb();
  const double heap1 = heap();
  EXPECT_LT(rss1 - rss0, 40 * 1024) << "viewer grew from " << rss0 << " kB to " << rss1 << " kB";
  EXPECT_LT(heap1 - heap0, 20e6) << "page heap grew from " << heap0 << " to " << heap1 << " bytes";
  // And the page's grid equals the last map everywhere.
  const auto sum = browser_->eval("botlab.state.map.cells.reduce((a, v) => a + v, 0)");
  ASSERT_TRUE(sum);
  long expected = 0;
  for (const auto c : g.cells) expected += c;
  EXPECT_EQ(sum->get<long>(), expected);
}
