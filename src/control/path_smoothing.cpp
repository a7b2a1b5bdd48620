#include "control/path_smoothing.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tango::control {

PathPose cellPosition(BevCell cell, const BevConfig& bev, bool reference_compat) {
  const double cs = bev.cell_size_m;
  if (reference_compat) {
    // The reference's lookup tables are float32 (torch.arange), exact for 0.125 m cells.
    return {static_cast<float>(-bev.x_half_width_m + cs * cell.col), static_cast<float>(cs * cell.row), 0.0};
  }
  return {-bev.x_half_width_m + cs * (cell.col + 0.5), cs * (cell.row + bev.z_offset_cells + 0.5), 0.0};
}

void notAKnotSpline(const std::vector<double>& t, const std::vector<double>& y, const std::vector<double>& at,
                    std::vector<double>& out) {
  const int m = static_cast<int>(t.size());
  require(m >= 4 && y.size() == t.size(), "notAKnotSpline: {} knots and {} values: expected >= 4 of each", m,
          y.size());
  const int n = m - 1;  // intervals
  std::vector<double> h(n);
  for (int i = 0; i < n; ++i) {
    h[i] = t[i + 1] - t[i];
    require(h[i] > 0.0 && std::isfinite(h[i]), "notAKnotSpline: parameter not strictly increasing at {}", i);
  }
  // Second derivatives M_1..M_{n-1} from the tridiagonal continuity rows, with M_0 and
  // M_n eliminated by the not-a-knot conditions (third derivative continuous at t_1, t_{n-1}).
  const int k = n - 1;
  std::vector<double> a(k), b(k), c(k), r(k), M(m);
  for (int j = 0; j < k; ++j) {
    const int i = j + 1;
    a[j] = h[i - 1];
    b[j] = 2.0 * (h[i - 1] + h[i]);
    c[j] = h[i];
    r[j] = 6.0 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
  }
  b[0] += h[0] * (h[0] + h[1]) / h[1];
  c[0] -= h[0] * h[0] / h[1];
  b[k - 1] += h[n - 1] * (h[n - 2] + h[n - 1]) / h[n - 2];
  a[k - 1] -= h[n - 1] * h[n - 1] / h[n - 2];
  for (int j = 1; j < k; ++j) {  // Thomas forward sweep
    const double f = a[j] / b[j - 1];
    b[j] -= f * c[j - 1];
    r[j] -= f * r[j - 1];
  }
  M[k] = r[k - 1] / b[k - 1];
  for (int j = k - 2; j >= 0; --j) M[j + 1] = (r[j] - c[j] * M[j + 2]) / b[j];
  M[0] = ((h[0] + h[1]) * M[1] - h[0] * M[2]) / h[1];
  M[n] = ((h[n - 2] + h[n - 1]) * M[n - 1] - h[n - 1] * M[n - 2]) / h[n - 2];

  out.resize(at.size());
  int i = 0;
  for (std::size_t s = 0; s < at.size(); ++s) {
    const double x = at[s];
    while (i < n - 1 && x > t[i + 1]) ++i;
    while (i > 0 && x < t[i]) --i;
    const double hi = h[i], p = t[i + 1] - x, q = x - t[i];
    out[s] = M[i] * p * p * p / (6.0 * hi) + M[i + 1] * q * q * q / (6.0 * hi) + (y[i] / hi - M[i] * hi / 6.0) * p +
             (y[i + 1] / hi - M[i + 1] * hi / 6.0) * q;
  }
}

namespace {

// Samples the line (m = 2) or the parabola (m = 3) through the points at `at`.
double lowOrderInterpolant(const std::vector<double>& t, const std::vector<double>& y, double x) {
  if (t.size() == 2) return y[0] + (y[1] - y[0]) * (x - t[0]) / (t[1] - t[0]);
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    double l = 1.0;
    for (int j = 0; j < 3; ++j)
      if (j != i) l *= (x - t[j]) / (t[i] - t[j]);
    s += l * y[i];
  }
  return s;
}

}  // namespace

void smoothPath(const std::vector<BevCell>& cells, const BevConfig& bev, int stride, int samples,
                bool reference_compat, SmoothedPath& out) {
  require(cells.size() >= 2, "smoothPath: {} cells: expected >= 2", cells.size());
  require(stride >= 1 && samples >= 2, "smoothPath: stride {} samples {}: expected >= 1 and >= 2", stride, samples);
  const int n = static_cast<int>(cells.size());
  std::vector<double> xs, zs;
  const int step = n > stride ? stride : 1;  // the reference subsamples only paths longer than the stride
  for (int i = 0; i < n; i += step) {
    const PathPose p = cellPosition(cells[i], bev, reference_compat);
    xs.push_back(p.x_m);
    zs.push_back(p.z_m);
  }
  if (!reference_compat && (n - 1) % step != 0) {
    const PathPose p = cellPosition(cells.back(), bev, false);
    xs.push_back(p.x_m);
    zs.push_back(p.z_m);
  }
  const int m = static_cast<int>(xs.size());
  out.kept_points = m;
  out.poses.clear();

  std::vector<double> t(m, 0.0);
  if (reference_compat) {
    // float32 cumulative squared steps (the reference's arrays), then / m in float64.
    float acc = 0.f;
    for (int i = 1; i < m; ++i) {
      const float dx = static_cast<float>(xs[i]) - static_cast<float>(xs[i - 1]);
      const float dz = static_cast<float>(zs[i]) - static_cast<float>(zs[i - 1]);
      acc = acc + (dx * dx + dz * dz);
      t[i] = static_cast<double>(acc) / m;
    }
  } else {
    for (int i = 1; i < m; ++i) t[i] = t[i - 1] + std::hypot(xs[i] - xs[i - 1], zs[i] - zs[i - 1]);
  }

  out.spline_used = m >= 4 || !reference_compat;
  if (!out.spline_used) {
    // Raw points; the reference's tangents are float32 here.
    for (int i = 0; i < m; ++i) {
      double heading = 0.0;
      if (i > 0)
        heading = std::atan2(static_cast<float>(xs[i] - xs[i - 1]), static_cast<float>(zs[i] - zs[i - 1]));
      out.poses.push_back({xs[i], zs[i], heading});
    }
    return;
  }
  std::vector<double> at(samples), sx, sz;
  const double stepT = t[m - 1] / (samples - 1);  // numpy linspace: i * step, last = stop
  for (int i = 0; i < samples; ++i) at[i] = i * stepT;
  at[samples - 1] = t[m - 1];
  if (m >= 4) {
    notAKnotSpline(t, xs, at, sx);
    notAKnotSpline(t, zs, at, sz);
  } else {
    sx.resize(samples);
    sz.resize(samples);
    for (int i = 0; i < samples; ++i) {
      sx[i] = lowOrderInterpolant(t, xs, at[i]);
      sz[i] = lowOrderInterpolant(t, zs, at[i]);
    }
  }
  for (int i = 0; i < samples; ++i) {
    const double heading = i == 0 ? 0.0 : std::atan2(sx[i] - sx[i - 1], sz[i] - sz[i - 1]);
    out.poses.push_back({sx[i], sz[i], heading});
  }
}

}  // namespace tango::control
