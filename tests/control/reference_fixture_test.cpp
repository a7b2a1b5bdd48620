// Cross-check against the reference controller's formulas (docs/reference.md §11, §12): inputs are
// saved as .npy files and read back through the library's loader, and the expected
// outputs are computed here by a direct transcription of the reference's steps (its
// array expressions, networkx graph construction and Dijkstra, scipy's interpolating
// spline as a dense linear solve) that shares no code with src/control. Run with
// reference_compat, the outputs must agree bit for bit (BEV, margin, cost map, goal cell,
// path cells) and the yaw to rounding.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <numbers>
#include <queue>

#include "control/control_io.hpp"
#include "control/tango_controller.hpp"
#include "control/test_scene.hpp"
#include "core/npy.hpp"
#include "test_util.hpp"

namespace tango::control {
namespace {

constexpr int kW = 320, kH = 240, kN = 80;

// ---- the reference, transcribed -------------------------------------------------------
struct Reference {
  cv::Mat free, eroded, cost;  // 80x80: uint8, uint8, float
  int eroded_sum = 0;
  int goal_x = 0, goal_y = 0;  // (col, row)
  std::vector<std::pair<int, int>> path;  // (x = col, y = row)
  bool tango = false;
  double theta = 0.0;  // theta_control (> 0 = right)
};

Reference runReference(const cv::Mat& depth, const cv::Mat& trav, const cv::Mat& goal) {
  const double t = std::tan(120.0 * std::numbers::pi / 180.0 / 2.0);
  const double fx = (kW / 2.0) / t, fy = (kH / 2.0) / t, cx = kW / 2.0, cy = kH / 2.0;
  Reference ref;
  // compute_goal_point (float32 tensors)
  float gmin = goal.at<float>(0, 0);
  for (int r = 0; r < kH; ++r)
    for (int c = 0; c < kW; ++c) gmin = std::min(gmin, goal.at<float>(r, c));
  float dstar = -1;
  for (int r = 0; r < kH; ++r)
    for (int c = 0; c < kW; ++c)
      if (goal.at<float>(r, c) == gmin) dstar = std::max(dstar, depth.at<float>(r, c));
  std::vector<int> rows_, cols_;
  for (int r = 0; r < kH; ++r)
    for (int c = 0; c < kW; ++c)
      if (depth.at<float>(r, c) == dstar && goal.at<float>(r, c) == gmin) {
        rows_.push_back(r);
        cols_.push_back(c);
      }
  std::vector<int> flat = rows_;
  flat.insert(flat.end(), cols_.begin(), cols_.end());
  const int pu = flat[1], pv = flat[0];
  const float gd = depth.at<float>(pv, pu);
  const float gx = gd * (static_cast<float>(1.0 / fx) * pu + static_cast<float>(-cx / fx));
  ref.goal_x = std::clamp(static_cast<int>(gx / 0.125f) + 40, 0, kN - 1);
  ref.goal_y = std::clamp(static_cast<int>(gd / 0.125f) - 3, 0, kN - 1);
  // compute_relative_bev
  cv::Mat occ(kN, kN, CV_32S, cv::Scalar(0)), fr(kN, kN, CV_32S, cv::Scalar(0));
  for (int r = 0; r < kH; ++r)
    for (int c = 0; c < kW; ++c) {
      const double d = depth.at<float>(r, c);
      const double X = d * (c - cx) / fx, Y = d * (r - cy) / fy, Z = d;
      if (!(X > -5 && X < 5 && Y > 0 && Y < 10 && Z > 0 && Z < 10)) continue;
      const int ix = static_cast<int>(std::floor(X / 0.125)) + 40;
      int iz = static_cast<int>(std::floor(Z / 0.125)) - 3;
      if (iz < 0) iz += kN;  // Python negative index
      (trav.at<std::uint8_t>(r, c) ? fr : occ).at<int>(iz, ix) += 1;
    }
  ref.free = cv::Mat(kN, kN, CV_8U);
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j)
      ref.free.at<std::uint8_t>(i, j) = std::clamp((fr.at<int>(i, j) > 0) - (occ.at<int>(i, j) > 0), 0, 1);
  // add_safety_margin: kornia erosion, 2x2 ones, origin (1, 1), geodesic border
  ref.eroded = cv::Mat(kN, kN, CV_8U);
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) {
      int m = 1;
      for (auto [di, dj] : {std::pair{-1, -1}, {-1, 0}, {0, -1}, {0, 0}}) {
        const int a = i + di, b = j + dj;
        if (a >= 0 && b >= 0) m = std::min<int>(m, ref.free.at<std::uint8_t>(a, b));
      }
      ref.eroded.at<std::uint8_t>(i, j) = m;
      ref.eroded_sum += m;
    }
  if (!(ref.eroded_sum > 10)) return ref;
  // box_blur 5x5 'reflect', cost = (1 - blur) * 1000 + 1, graph cost = cost - min(cost)
  auto mirror = [](int i) { return i < 0 ? -i : (i >= kN ? 2 * kN - 2 - i : i); };
  ref.cost = cv::Mat(kN, kN, CV_32F);
  float cmin = 1e30f;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) {
      int s = 0;
      for (int a = -2; a <= 2; ++a)
        for (int b = -2; b <= 2; ++b) s += ref.eroded.at<std::uint8_t>(mirror(i + a), mirror(j + b));
      const float blur = static_cast<float>(s) / 25.0f;
      ref.cost.at<float>(i, j) = (1.0f - blur) * 1000.0f + 1.0f;
      cmin = std::min(cmin, ref.cost.at<float>(i, j));
    }
  ref.cost -= cmin;
  // CostMapGraphNX.build_graph: insertion-ordered adjacency, last add_edge wins the weight
  auto id = [](int x, int y) { return y * kN + x; };
  std::vector<std::vector<int>> adj(kN * kN);
  std::map<std::pair<int, int>, double> weight;
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x)
      for (auto [nx, ny] : {std::pair{x, y + 1}, {x + 1, y}, {x, y - 1}, {x - 1, y}, {x + 1, y + 1}, {x + 1, y - 1},
                            {x - 1, y - 1}, {x - 1, y + 1}}) {
        if (nx < 0 || nx >= kN || ny < 0 || ny >= kN) continue;
        const double w = static_cast<double>(ref.cost.at<float>(ny, nx)) + std::sqrt(double((x - nx) * (x - nx) + (y - ny) * (y - ny)));
        const int a = id(x, y), b = id(nx, ny);
        const auto key = std::minmax(a, b);
        if (!weight.count(key)) {
          adj[a].push_back(b);
          adj[b].push_back(a);
        }
        weight[key] = w;
      }
  // networkx _dijkstra_multisource with target and paths
  const int src = id(40, 0), dst = id(ref.goal_x, ref.goal_y);
  using Item = std::tuple<double, long, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> fringe;
  std::map<int, double> dist, seen;
  std::map<int, std::vector<int>> paths;
  long counter = 0;
  seen[src] = 0;
  paths[src] = {src};
  fringe.push({0.0, counter++, src});
  while (!fringe.empty()) {
    auto [d, unused, v] = fringe.top();
    fringe.pop();
    if (dist.count(v)) continue;
    dist[v] = d;
    if (v == dst) break;
    for (int u : adj[v]) {
      const double vu = dist[v] + weight[std::minmax(u, v)];
      if (dist.count(u)) continue;
      if (!seen.count(u) || vu < seen[u]) {
        seen[u] = vu;
        fringe.push({vu, counter++, u});
        paths[u] = paths[v];
        paths[u].push_back(u);
      }
    }
  }
  for (int v : paths[dst]) ref.path.push_back({v % kN, v / kN});
  if (ref.path.size() <= 1) return ref;
  // get_point_poses_numpy
  std::vector<float> xs, zs;
  for (std::size_t i = 0; i < ref.path.size(); i += (ref.path.size() > 5 ? 5 : 1)) {
    xs.push_back(-5.0f + 0.125f * ref.path[i].first);
    zs.push_back(0.125f * ref.path[i].second);
  }
  const int m = static_cast<int>(xs.size());
  std::vector<double> tt(m, 0.0);
  float acc = 0;
  for (int i = 1; i < m; ++i) {
    acc += (xs[i] - xs[i - 1]) * (xs[i] - xs[i - 1]) + (zs[i] - zs[i - 1]) * (zs[i] - zs[i - 1]);
    tt[i] = static_cast<double>(acc) / m;
  }
  double theta1;
  if (m >= 4) {
    // Piecewise cubic S_i(s) = a + b s + c s^2 + d s^3 (s = t - t_i), not-a-knot: d_0 = d_1, d_{n-2} = d_{n-1}.
    const int n = m - 1;
    auto fit = [&](const std::vector<float>& y) {
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4 * n, 4 * n);
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(4 * n);
      int row = 0;
      for (int i = 0; i < n; ++i) {
        const double h = tt[i + 1] - tt[i];
        A(row, 4 * i) = 1;
        rhs(row++) = y[i];
        A.row(row).segment(4 * i, 4) << 1, h, h * h, h * h * h;
        rhs(row++) = y[i + 1];
        if (i + 1 < n) {
          A.row(row).segment(4 * i, 4) << 0, 1, 2 * h, 3 * h * h;
          A(row++, 4 * (i + 1) + 1) = -1;
          A.row(row).segment(4 * i, 4) << 0, 0, 2, 6 * h;
          A(row++, 4 * (i + 1) + 2) = -2;
        }
      }
      A(row, 3) = 1;
      A(row++, 7) = -1;
      A(row, 4 * (n - 2) + 3) = 1;
      A(row++, 4 * (n - 1) + 3) = -1;
      return Eigen::VectorXd(A.fullPivLu().solve(rhs));
    };
    const Eigen::VectorXd cxs = fit(xs), czs = fit(zs);
    const double s1 = tt[m - 1] / 19.0;  // linspace(0, t[-1], 20)[1]
    auto eval = [&](const Eigen::VectorXd& k, double s) {
      int i = 0;
      while (i < n - 1 && s > tt[i + 1]) ++i;
      const double u = s - tt[i];
      return k(4 * i) + k(4 * i + 1) * u + k(4 * i + 2) * u * u + k(4 * i + 3) * u * u * u;
    };
    theta1 = std::atan2(eval(cxs, s1) - eval(cxs, 0), eval(czs, s1) - eval(czs, 0));
  } else {
    theta1 = std::atan2(xs[1] - xs[0], zs[1] - zs[0]);  // float32 raw points
  }
  ref.tango = true;
  ref.theta = 0.25 * (theta1 - 0.0);
  return ref;
}

// ---- fixtures -----------------------------------------------------------------------
struct Fixture {
  const char* name;
  test::Scene scene;
  bool jitter;
};

std::vector<Fixture> fixtures() {
  std::vector<Fixture> f;
  test::Scene obstacle;  // obstacle ahead-left, goal 3 m ahead: a path of > 15 cells (spline)
  obstacle.boxes = {{-0.8, 0.1, 1.0, 1.3, 0.6}, {0.0, 0.12, 3.0, 3.2, 2.0, 0.0f}, {1.2, 1.5, 4.0, 4.5, 1.0, 4.0f}};
  f.push_back({"spline", obstacle, true});
  test::Scene near;  // goal 1.5 m ahead-right: 6-15 cells, no spline in the reference
  near.boxes = {{0.4, 0.6, 1.5, 1.7, 0.8, 0.0f}, {-1.0, -0.7, 2.0, 2.3, 1.0, 3.0f}};
  f.push_back({"raw", near, true});
  test::Scene ties;  // flat goal face without jitter: tied farthest pixels (mixed indices)
  ties.boxes = {{-1.6, -1.5, 0.0, 9.0, 2.0}, {1.5, 1.6, 0.0, 9.0, 2.0}, {-0.3, 0.3, 5.0, 5.3, 1.0, 0.0f}};
  f.push_back({"ties", ties, false});
  return f;
}

TEST(ReferenceFixture, SavedInputsMatchTheReferenceFormulas) {
  CameraConfig cam;
  cam.reference_intrinsics = true;
  const Intrinsics k = Intrinsics::fromConfig(cam);
  for (const Fixture& fx : fixtures()) {
    SCOPED_TRACE(fx.name);
    test::Frame frame = test::render(fx.scene, k);
    if (fx.jitter) test::jitterDepth(frame, 1e-4, 5);
    const auto dir = tango::test::tempDir(fx.name);
    writeNpy(dir / "depth.npy", frame.depth);
    writeNpy(dir / "traversable.npy", frame.traversable);
    writeNpy(dir / "goal_mask.npy", frame.goal_mask);

    ControlInput in;
    in.depth = loadControlArray(dir / "depth.npy", ArrayKind::kDepth);
    in.traversable = loadControlArray(dir / "traversable.npy", ArrayKind::kTraversable);
    in.goal_mask = loadControlArray(dir / "goal_mask.npy", ArrayKind::kGoalMask);
    TangoControllerConfig cfg;
    cfg.reference_compat = true;
    TangoController controller(cfg, controllerIntrinsics(CameraConfig{}, true));
    const ControlOutput out = controller.step(in);
    const Reference ref = runReference(in.depth, in.traversable, in.goal_mask);
    ASSERT_TRUE(out.tango.goal.goal_known);  // the goal object is in view

    EXPECT_EQ(cv::countNonZero(out.tango.bev.free != ref.free), 0);
    EXPECT_EQ(cv::countNonZero(out.tango.eroded != ref.eroded), 0);
    EXPECT_EQ(out.tango.free_cells, ref.eroded_sum);
    EXPECT_EQ(out.tango.goal.cell, (BevCell{ref.goal_y, ref.goal_x}));
    ASSERT_TRUE(ref.tango);
    ASSERT_FALSE(out.tango.cost.empty());
    EXPECT_EQ(cv::countNonZero(out.tango.cost != ref.cost), 0);
    ASSERT_EQ(out.tango.cells.size(), ref.path.size());
    for (std::size_t i = 0; i < ref.path.size(); ++i)
      EXPECT_EQ(out.tango.cells[i], (BevCell{ref.path[i].second, ref.path[i].first})) << i;
    EXPECT_EQ(out.acting, ActingController::kTango);
    EXPECT_NEAR(out.command.yaw_rad, ref.theta, 1e-9);
    EXPECT_DOUBLE_EQ(out.command.v_m, 0.05);
  }
}

TEST(ReferenceFixture, FixturesCoverEveryBranch) {
  // Guards the fixtures themselves: spline and raw smoothing and the tie quirk all occur.
  CameraConfig cam;
  cam.reference_intrinsics = true;
  const Intrinsics k = Intrinsics::fromConfig(cam);
  TangoControllerConfig cfg;
  cfg.reference_compat = true;
  std::vector<bool> spline;
  int max_ties = 0;
  for (const Fixture& fx : fixtures()) {
    test::Frame frame = test::render(fx.scene, k);
    if (fx.jitter) test::jitterDepth(frame, 1e-4, 5);
    TangoController controller(cfg, k);
    const ControlOutput out = controller.step(frame.input());
    spline.push_back(out.tango.path.spline_used);
    EXPECT_EQ(out.tango.goal.min_cost, 0.0f) << fx.name;
    max_ties = std::max(max_ties, out.tango.goal.tied_pixels);
  }
  EXPECT_EQ(spline, (std::vector<bool>{true, false, true}));
  EXPECT_GE(max_ties, 2);
}

TEST(ReferenceFixture, FallbackMatchesControlWithMaskOnInstances) {
  // No traversable floor: the reference calls control_with_mask(semantic, goal, gain=1, tao=10)
  // and drives 0.01 m. Expected value transcribed from robohop.py.
  CameraConfig cam;
  cam.reference_intrinsics = true;
  const Intrinsics k = Intrinsics::fromConfig(cam);
  test::Scene s;
  s.floor_traversable = false;
  s.floor_cost = 100.f;
  s.boxes = {{1.0, 1.5, 3.0, 3.5, 1.0, 0.0f}, {-1.5, -1.0, 3.0, 3.5, 1.0, 6.0f}, {-0.2, 0.2, 6.0, 6.2, 1.0, 2.0f}};
  const test::Frame f = test::render(s, k);
  const auto dir = tango::test::tempDir("fallback");
  writeNpy(dir / "instances.npy", f.instances);
  ControlInput in = f.input();
  loadSegmentsInput(dir / "instances.npy", in);
  ASSERT_FALSE(in.instances.empty());
  TangoControllerConfig cfg;
  cfg.reference_compat = true;
  TangoController controller(cfg, k);
  const ControlOutput out = controller.step(in);
  // Reference: per unique id, mean (row, col), pl = goal at the first pixel; pls < 99.
  std::map<int, std::tuple<double, double, long, float>> acc;  // sum r, sum c, n, first pl
  for (int r = 0; r < kH; ++r)
    for (int c = 0; c < kW; ++c) {
      auto [it, fresh] = acc.try_emplace(f.instances.at<int>(r, c), 0.0, 0.0, 0L, f.goal_mask.at<float>(r, c));
      std::get<0>(it->second) += r;
      std::get<1>(it->second) += c;
      std::get<2>(it->second) += 1;
    }
  std::vector<double> pls, xs;
  for (auto& [id, a] : acc)
    if (std::get<3>(a) < 99) {
      pls.push_back(std::get<3>(a));
      xs.push_back(std::get<1>(a) / std::get<2>(a));
    }
  ASSERT_EQ(pls.size(), 3u);
  const double lo = *std::min_element(pls.begin(), pls.end()), hi = *std::max_element(pls.begin(), pls.end());
  double sw = 0, sx = 0;
  for (std::size_t i = 0; i < pls.size(); ++i) {
    const double w = std::exp(10.0 * (1.0 - (pls[i] - lo) / (hi - lo)));
    sw += w;
    sx += w * (xs[i] - kW / 2);
  }
  const double omega = -(sx / sw) * 1.0 / (kW / 2);
  EXPECT_EQ(out.acting, ActingController::kRoboHop);
  EXPECT_NEAR(out.command.yaw_rad, -omega, 1e-12);  // theta_control = -omega
  EXPECT_DOUBLE_EQ(out.command.v_m, 0.01);
}

}  // namespace
}  // namespace tango::control
