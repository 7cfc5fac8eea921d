#include "reference/transcription.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ttsep::reference {

namespace {
// The first and last stretch of the line (up to kGradedLength_m, a fixed length, so that the
// number of graded intervals grows with K) are graded, x = L (k/M)^3 from the end: from rest under
// full power v ~ x^(1/3), and the time of an interval from rest dx / m_k is off by a fixed fraction;
// with the first interval O(h^3) long that is O(h^2), so the scheme stays second order. A graded
// stretch of a fixed number of intervals would only shrink the constant of an O(h^(2/3)) error.
// Into x_n the final brake (E linear in x, which the time rule integrates exactly) must fit into
// the last interval, which needs short intervals on coarse meshes.
constexpr double kGradedLength_m = 1000.0;
}  // namespace

Transcription::Transcription(const ReferenceProblem& problem, const ReferenceOptions& options)
    : problem_(problem), k_(problem.n_trains()) {
  build_mesh(options);
  per_train_ = 4 * n_ + 2;
  build_structure();
}

void Transcription::build_mesh(const ReferenceOptions& options) {
  const std::vector<double>& s = problem_.signals_m;
  const int n = static_cast<int>(s.size()) - 1;
  std::vector<double> changes;
  for (const ProfileRow& r : problem_.gradient_permille) changes.push_back(r.start_m);
  for (const ProfileRow& r : problem_.speed_limit_mps) changes.push_back(r.start_m);
  std::sort(changes.begin(), changes.end());
  x_.assign(1, s.front());
  signal_node_.assign(1, 0);
  for (int j = 1; j <= n; ++j) {
    const double a = s[j - 1], b = s[j], len = b - a;
    const int m = std::max(options.min_intervals_per_section,
                           static_cast<int>(std::ceil(options.points_per_km * len / 1000.0 - 1e-9)));
    const double h = len / m;
    // The section's pieces between profile changes, each meshed at about the section's spacing
    // (a section without a change is one piece of m intervals, as on level track).
    std::vector<double> cut = {a};
    for (double c : changes)
      if (c > a && c < b && c > cut.back()) cut.push_back(c);
    cut.push_back(b);
    const int pieces = static_cast<int>(cut.size()) - 1;
    for (int p = 0; p < pieces; ++p) {
      const int mp = pieces == 1
                         ? m
                         : std::max(1, static_cast<int>(std::ceil((cut[p + 1] - cut[p]) / h - 1e-9)));
      mesh_piece(cut[p], cut[p + 1], mp, options.graded_ends && j == 1 && p == 0,
                 options.graded_ends && j == n && p == pieces - 1);
    }
    signal_node_.push_back(static_cast<int>(x_.size()) - 1);
  }
  n_ = static_cast<int>(x_.size()) - 1;
  dx_.resize(n_);
  for (int k = 0; k < n_; ++k) dx_[k] = x_[k + 1] - x_[k];
  // Each interval lies on one piece: its gradient and limit are those at its midpoint.
  std::vector<double> limit(n_), permille(n_);
  for (int k = 0; k < n_; ++k) {
    const double mid = 0.5 * (x_[k] + x_[k + 1]);
    limit[k] = problem_.speed_limit_at(mid);
    permille[k] = problem_.permille_at(mid);
  }
  node_limit_.assign(n_ + 1, std::numeric_limits<double>::infinity());
  for (int k = 0; k <= n_; ++k) {
    if (k > 0) node_limit_[k] = std::min(node_limit_[k], limit[k - 1]);
    if (k < n_) node_limit_[k] = std::min(node_limit_[k], limit[k]);
  }
  accel_.assign(k_, std::vector<double>(n_));
  for (int i = 0; i < k_; ++i)
    for (int k = 0; k < n_; ++k) accel_[i][k] = train(i).gradient_accel_mps2(permille[k]);
}

void Transcription::mesh_piece(double a, double b, int m, bool start, bool end) {
  const double h = (b - a) / m;
  // Graded stretches at x_0 and x_n: a whole number of uniform intervals, at most
  // kGradedLength_m, at most half the piece when it has both.
  const int cap = (start && end) ? m / 2 : m;
  const int g = std::min(cap, static_cast<int>(std::floor(kGradedLength_m / h + 1e-9)));
  const int g_start = start ? std::max(g, 0) : 0, g_end = end ? std::max(g, 0) : 0;
  // x = a + L u^3 from the start, x = b - L u^3 towards the end, u = k / M: M = 3 g makes the
  // graded interval next to the uniform ones as long as they are.
  for (int k = 1; k <= 3 * g_start; ++k) {
    const double u = static_cast<double>(k) / (3 * g_start);
    x_.push_back(a + g_start * h * u * u * u);
  }
  for (int k = g_start + 1; k <= m - g_end; ++k) x_.push_back(k == m ? b : a + h * k);
  for (int k = 3 * g_end - 1; k >= 0; --k) {
    const double u = static_cast<double>(k) / (3 * g_end);
    x_.push_back(k == 0 ? b : b - g_end * h * u * u * u);
  }
}

double Transcription::speed_cap(int i, int k) const {
  return std::min(node_limit_[k], train(i).max_speed_mps);
}

void Transcription::build_structure() {
  jac_row_.clear();
  jac_col_.clear();
  auto add = [&](int r, int c) {
    jac_row_.push_back(r);
    jac_col_.push_back(c);
  };
  for (int i = 0; i < k_; ++i) {
    for (int k = 0; k < n_; ++k) {
      add(motion_row(i, k), v_index(i, k));
      add(motion_row(i, k), v_index(i, k + 1));
      add(motion_row(i, k), f_index(i, k));
      add(motion_row(i, k), b_index(i, k));
      add(time_row(i, k), t_index(i, k));
      add(time_row(i, k), t_index(i, k + 1));
      add(time_row(i, k), v_index(i, k));
      add(time_row(i, k), v_index(i, k + 1));
      add(power_row(i, k), f_index(i, k));
      add(power_row(i, k), t_index(i, k));
      add(power_row(i, k), t_index(i, k + 1));
    }
  }
  for (int i = 0; i + 1 < k_; ++i) {
    for (int p = 0; p < n_separation(); ++p) {
      add(separation_row(i, p), t_index(i, signal_node_[problem_.separation[p].leader_signal]));
      add(separation_row(i, p), t_index(i + 1, signal_node_[problem_.separation[p].follower_signal]));
    }
  }

  hess_row_.clear();
  hess_col_.clear();
  auto addh = [&](int r, int c) {
    hess_row_.push_back(std::max(r, c));
    hess_col_.push_back(std::min(r, c));
  };
  // Only the speeds enter nonlinearly: v_k with itself and with its neighbour v_{k+1}.
  for (int i = 0; i < k_; ++i) {
    for (int k = 0; k <= n_; ++k) addh(v_index(i, k), v_index(i, k));
    for (int k = 0; k < n_; ++k) addh(v_index(i, k + 1), v_index(i, k));
  }
}

void Transcription::bounds(double* x_lo, double* x_hi, double* g_lo, double* g_hi) const {
  constexpr double inf = 1e20;  // IPOPT's default nlp_upper_bound_inf
  for (int i = 0; i < k_; ++i) {
    const ReferenceTrain& tr = train(i);
    for (int k = 0; k <= n_; ++k) {
      x_lo[v_index(i, k)] = 0.0;
      x_hi[v_index(i, k)] = (k == 0 || k == n_) ? 0.0 : std::min(speed_cap(i, k), inf);
      x_lo[t_index(i, k)] = k == n_ ? tr.arrive_s : tr.depart_s;
      x_hi[t_index(i, k)] = k == 0 ? tr.depart_s : tr.arrive_s;
      if (k == n_) break;
      x_lo[f_index(i, k)] = 0.0;
      x_hi[f_index(i, k)] = std::min(tr.force_limit_mps2, inf);
      x_lo[b_index(i, k)] = 0.0;
      x_hi[b_index(i, k)] = tr.brake_mps2;
    }
    for (int j = 0; j <= problem_.n_sections(); ++j) {
      const int k = t_index(i, signal_node_[j]);
      if (!tr.earliest_s.empty()) x_lo[k] = std::max(x_lo[k], tr.earliest_s[j]);
      if (!tr.latest_s.empty()) x_hi[k] = std::min(x_hi[k], tr.latest_s[j]);
    }
    for (int k = 0; k < n_; ++k) {
      g_lo[motion_row(i, k)] = g_hi[motion_row(i, k)] = 0.0;
      g_lo[time_row(i, k)] = g_hi[time_row(i, k)] = 0.0;
      g_lo[power_row(i, k)] = -inf;
      g_hi[power_row(i, k)] = 0.0;
    }
  }
  for (int i = 0; i + 1 < k_; ++i) {
    for (int p = 0; p < n_separation(); ++p) {
      g_lo[separation_row(i, p)] = -inf;
      g_hi[separation_row(i, p)] = 0.0;
    }
  }
}

namespace {

// phi(v) = v r(v) = P: the top speed, by bisection (phi increases from 0).
double top_speed(const ReferenceTrain& tr) {
  double lo = 0.0, hi = 1.0;
  while (hi * tr.resistance(hi) < tr.power_w_per_kg && hi < 1e6) hi *= 2.0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mid * tr.resistance(mid) < tr.power_w_per_kg ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

std::vector<double> Transcription::drivable_profile(int i, const std::vector<double>& cap) const {
  // Speeds under the caps (and the speed limits) reachable with 70 % of the traction from rest and
  // braking at 50 % of Q into x_n and into every lower cap: forward and backward passes in
  // E = v^2 / 2. On a gradient the traction may not keep a speed: the pass then lets it fall, but
  // to no less than half (a starting point, not a run).
  constexpr double kPowerShare = 0.7, kBrakeShare = 0.5;
  const ReferenceTrain& tr = train(i);
  std::vector<double> v(n_ + 1);
  v[0] = 0.0;
  for (int k = 0; k < n_; ++k) {
    const double a = accel_[i][k];
    double reach;
    if (v[k] == 0.0) {
      reach = std::cbrt(3.0 * kPowerShare * tr.power_w_per_kg * dx_[k]);  // v^3 = 3 P x from rest
      if (std::isfinite(tr.force_limit_mps2))
        reach = std::min(reach, std::sqrt(2.0 * dx_[k] * kPowerShare * tr.force_limit_mps2));
    } else {
      const double force = std::min(tr.power_w_per_kg / v[k], tr.force_limit_mps2);
      const double accel = kPowerShare * (force - tr.resistance(v[k])) + a;
      reach = std::sqrt(std::max(v[k] * v[k] + 2.0 * dx_[k] * accel, 0.25 * v[k] * v[k]));
    }
    v[k + 1] = std::min({reach, cap[k + 1], speed_cap(i, k + 1)});
  }
  v[n_] = 0.0;
  for (int k = n_ - 1; k > 0; --k) {
    const double decel =
        std::max(kBrakeShare * tr.brake_mps2 + tr.resistance(v[k + 1]) - accel_[i][k],
                 0.1 * tr.brake_mps2);
    v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] + 2.0 * dx_[k] * decel));
  }
  // The time rows divide by v_k + v_{k+1}: keep every interior speed positive.
  for (int k = 1; k < n_; ++k) v[k] = std::max(v[k], 1e-3);
  return v;
}

void Transcription::starting_point(double* x) const {
  const int n = problem_.n_sections();
  std::vector<std::vector<double>> speed(k_);
  std::vector<std::vector<double>> target(k_, std::vector<double>(n + 1));
  // Each train's own run: one cruising speed under the drivable envelope, found by bisection so
  // that the run takes its journey time (or as close to it as 97 % of the top speed gets).
  for (int i = 0; i < k_; ++i) {
    const ReferenceTrain& tr = train(i);
    const double v_top = top_speed(tr), journey = tr.arrive_s - tr.depart_s;
    double lo = 1e-3 * v_top, hi = 0.97 * v_top;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      const std::vector<double> v = drivable_profile(i, std::vector<double>(n_ + 1, mid));
      (run_time(v) > journey ? lo : hi) = mid;
    }
    speed[i] = drivable_profile(i, std::vector<double>(n_ + 1, hi));
    const std::vector<double> t = node_times(speed[i]);
    for (int j = 0; j <= n; ++j)
      target[i][j] = tr.depart_s + journey * t[signal_node_[j]] / t[n_];
  }
  // Where a pair breaks t_i(x_j) <= t_{i+1}(x_{j-1}), both trains meet halfway (at the fixed
  // departure or arrival when one side is fixed); within one pair both target sequences stay
  // increasing. A middle train is moved by the pairs on both sides, so the pairs are swept until
  // none moves (one sweep settles two trains; a few more settle a fleet, and what is left of a
  // timetable too tight for this is IPOPT's to repair).
  bool moved = false;
  for (int sweep = 0; sweep < 4 * k_; ++sweep) {
    bool moved_now = false;
    for (int i = 0; i + 1 < k_; ++i) {
      for (const SeparationPair& p : problem_.separation) {
        double& lead = target[i][p.leader_signal];
        double& follow = target[i + 1][p.follower_signal];
        if (lead <= follow) continue;
        const bool lead_fixed = p.leader_signal == 0 || p.leader_signal == n;
        const bool follow_fixed = p.follower_signal == 0 || p.follower_signal == n;
        const double meet = lead_fixed ? lead : follow_fixed ? follow : 0.5 * (lead + follow);
        if (!lead_fixed) lead = meet;
        if (!follow_fixed) follow = meet;
        moved_now = true;
      }
    }
    moved = moved || moved_now;
    if (!moved_now) break;
  }
  for (int i = 0; i < k_ && moved; ++i) {
    // Section caps scaled until each section takes its target time (a fixed-point sweep; what it
    // misses is spread over the section's node times below).
    const double v_top = top_speed(train(i));
    std::vector<double> section_cap(n, *std::max_element(speed[i].begin(), speed[i].end()));
    for (int sweep = 0; sweep < 40; ++sweep) {
      std::vector<double> cap(n_ + 1);
      for (int j = 0; j < n; ++j)
        for (int k = signal_node_[j]; k <= signal_node_[j + 1]; ++k)
          cap[k] = k == signal_node_[j] && j > 0 ? std::min(cap[k], section_cap[j]) : section_cap[j];
      speed[i] = drivable_profile(i, cap);
      const std::vector<double> t = node_times(speed[i]);
      for (int j = 0; j < n; ++j) {
        const double want = target[i][j + 1] - target[i][j];
        const double have = t[signal_node_[j + 1]] - t[signal_node_[j]];
        section_cap[j] = std::clamp(section_cap[j] * have / want, 1e-3 * v_top, 0.97 * v_top);
      }
    }
  }
  for (int i = 0; i < k_; ++i) set_train(i, speed[i], target[i], x);
}

void Transcription::set_train(int i, const std::vector<double>& speed,
                              const std::vector<double>& target, double* x) const {
  const ReferenceTrain& tr = train(i);
  const int n = problem_.n_sections();
  const std::vector<double> t = node_times(speed);
  for (int k = 0; k <= n_; ++k) x[v_index(i, k)] = speed[k];
  for (int j = 0; j < n; ++j) {
    const int a = signal_node_[j], b = signal_node_[j + 1];
    for (int k = a; k <= b; ++k)
      x[t_index(i, k)] = target[j] + (target[j + 1] - target[j]) * (t[k] - t[a]) / (t[b] - t[a]);
  }
  x[t_index(i, 0)] = tr.depart_s;
  x[t_index(i, n_)] = tr.arrive_s;
  for (int k = 0; k < n_; ++k) {
    const double v = speed[k], v1 = speed[k + 1];
    const double net = (v1 * v1 - v * v) / (2.0 * dx_[k]) +
                       0.5 * (tr.resistance(v) + tr.resistance(v1)) - accel_[i][k];
    x[f_index(i, k)] = std::min(std::max(net, 0.0), tr.force_limit_mps2);
    x[b_index(i, k)] = std::min(std::max(-net, 0.0), tr.brake_mps2);
  }
}

WarmStart Transcription::interpolate_from(const Transcription& coarse, const WarmStart& sol) const {
  WarmStart w;
  w.x.assign(n_variables(), 0.0);
  Multipliers& m = w.multipliers;
  m.z_lower.assign(n_variables(), 0.0);
  m.z_upper.assign(n_variables(), 0.0);
  m.lambda.assign(n_constraints(), 0.0);
  const Multipliers& mc = sol.multipliers;
  const std::vector<double>& xcn = coarse.nodes_m();
  const double* xc = sol.x.data();
  for (int i = 0; i < k_; ++i) {
    std::vector<double> speed(n_ + 1), target;
    int c = 0;
    for (int k = 0; k <= n_; ++k) {
      while (c + 1 < coarse.n_intervals() && xcn[c + 1] <= x_[k]) ++c;
      // E = v^2 / 2 linear in x: the coarse interval's motion at its constant force, so the
      // motion rows hold with the coarse forces and a final brake stays a brake.
      const double u = std::clamp((x_[k] - xcn[c]) / (xcn[c + 1] - xcn[c]), 0.0, 1.0);
      const double v0 = xc[coarse.v_index(i, c)], v1 = xc[coarse.v_index(i, c + 1)];
      speed[k] = std::sqrt((1.0 - u) * v0 * v0 + u * v1 * v1);
    }
    // Keep every interior speed strictly positive: the time rows divide by v_k + v_{k+1}.
    for (int k = 1; k < n_; ++k) speed[k] = std::max(speed[k], 1e-3);
    speed[0] = speed[n_] = 0.0;
    for (int node : coarse.signal_nodes()) target.push_back(xc[coarse.t_index(i, node)]);
    set_train(i, speed, target, w.x.data());
    if (mc.lambda.empty()) continue;
    c = 0;
    for (int k = 0; k < n_; ++k) {
      const double mid = 0.5 * (x_[k] + x_[k + 1]);
      while (c + 1 < coarse.n_intervals() && xcn[c + 1] <= mid) ++c;
      const double ratio = dx_[k] / coarse.dx_[c];
      m.lambda[motion_row(i, k)] = ratio * mc.lambda[coarse.motion_row(i, c)];
      m.lambda[time_row(i, k)] = mc.lambda[coarse.time_row(i, c)];
      m.lambda[power_row(i, k)] = mc.lambda[coarse.power_row(i, c)];
      for (int idx : {0, 1}) {
        const int fine = idx == 0 ? f_index(i, k) : b_index(i, k);
        const int crs = idx == 0 ? coarse.f_index(i, c) : coarse.b_index(i, c);
        m.z_lower[fine] = ratio * mc.z_lower[crs];
        m.z_upper[fine] = ratio * mc.z_upper[crs];
      }
    }
  }
  if (!mc.lambda.empty())
    for (int i = 0; i + 1 < k_; ++i)
      for (int p = 0; p < n_separation(); ++p)
        m.lambda[separation_row(i, p)] = mc.lambda[coarse.separation_row(i, p)];
  return w;
}

std::vector<double> Transcription::node_times(const std::vector<double>& v) const {
  std::vector<double> t(n_ + 1, 0.0);
  for (int k = 0; k < n_; ++k) t[k + 1] = t[k] + 2.0 * dx_[k] / (v[k] + v[k + 1]);
  return t;
}

double Transcription::run_time(const std::vector<double>& v) const { return node_times(v)[n_]; }

double Transcription::objective(const double* x) const {
  double j = 0.0;
  for (int i = 0; i < k_; ++i)
    for (int k = 0; k < n_; ++k) j += x[f_index(i, k)] * dx_[k];
  return j;
}

void Transcription::objective_gradient(const double* x, double* grad) const {
  (void)x;
  std::fill(grad, grad + n_variables(), 0.0);
  for (int i = 0; i < k_; ++i)
    for (int k = 0; k < n_; ++k) grad[f_index(i, k)] = dx_[k];
}

void Transcription::constraints(const double* x, double* g) const {
  for (int i = 0; i < k_; ++i) {
    const ReferenceTrain& tr = train(i);
    for (int k = 0; k < n_; ++k) {
      const double v0 = x[v_index(i, k)], v1 = x[v_index(i, k + 1)];
      const double f = x[f_index(i, k)], b = x[b_index(i, k)];
      const double dt = x[t_index(i, k + 1)] - x[t_index(i, k)];
      g[motion_row(i, k)] = (v1 * v1 - v0 * v0) / (2.0 * dx_[k]) - f + b +
                            0.5 * (tr.resistance(v0) + tr.resistance(v1)) - accel_[i][k];
      g[time_row(i, k)] = dt - 2.0 * dx_[k] / (v0 + v1);
      g[power_row(i, k)] = f * dx_[k] / tr.power_w_per_kg - dt;
    }
  }
  for (int i = 0; i + 1 < k_; ++i) {
    for (int p = 0; p < n_separation(); ++p) {
      const SeparationPair& sp = problem_.separation[p];
      g[separation_row(i, p)] = x[t_index(i, signal_node_[sp.leader_signal])] -
                                x[t_index(i + 1, signal_node_[sp.follower_signal])];
    }
  }
}

void Transcription::jacobian_values(const double* x, double* values) const {
  double* out = values;
  for (int i = 0; i < k_; ++i) {
    const ReferenceTrain& tr = train(i);
    for (int k = 0; k < n_; ++k) {
      const double v0 = x[v_index(i, k)], v1 = x[v_index(i, k + 1)];
      const double dx = dx_[k], sum = v0 + v1;
      *out++ = -v0 / dx + 0.5 * (tr.r1_per_s + 2.0 * tr.r2_per_m * v0);
      *out++ = v1 / dx + 0.5 * (tr.r1_per_s + 2.0 * tr.r2_per_m * v1);
      *out++ = -1.0;
      *out++ = 1.0;
      *out++ = -1.0;
      *out++ = 1.0;
      *out++ = 2.0 * dx / (sum * sum);
      *out++ = 2.0 * dx / (sum * sum);
      *out++ = dx / tr.power_w_per_kg;
      *out++ = 1.0;
      *out++ = -1.0;
    }
  }
  for (int p = 0; p < (k_ - 1) * n_separation(); ++p) {
    *out++ = 1.0;
    *out++ = -1.0;
  }
}

void Transcription::hessian_values(const double* x, double obj_factor, const double* lambda,
                                   double* values) const {
  (void)obj_factor;  // the objective is linear
  double* out = values;
  for (int i = 0; i < k_; ++i) {
    const double r2 = train(i).r2_per_m;  // r'' / 2
    // d^2 (-2 dx / (v_k + v_{k+1})) / dv dv = -4 dx / (v_k + v_{k+1})^3 for every pair of the two
    std::vector<double> time_curv(n_);
    for (int k = 0; k < n_; ++k) {
      const double sum = x[v_index(i, k)] + x[v_index(i, k + 1)];
      time_curv[k] = -4.0 * dx_[k] / (sum * sum * sum) * lambda[time_row(i, k)];
    }
    for (int k = 0; k <= n_; ++k) {
      double vv = 0.0;
      if (k < n_) vv += lambda[motion_row(i, k)] * (-1.0 / dx_[k] + r2) + time_curv[k];  // left end
      if (k > 0) vv += lambda[motion_row(i, k - 1)] * (1.0 / dx_[k - 1] + r2) + time_curv[k - 1];
      *out++ = vv;
    }
    for (int k = 0; k < n_; ++k) *out++ = time_curv[k];
  }
}

ReferenceTrainResult Transcription::train_result(int i, const double* x) const {
  ReferenceTrainResult r;
  r.x_m = x_;
  r.v_mps.resize(n_ + 1);
  r.t_s.resize(n_ + 1);
  r.traction_mps2.resize(n_);
  r.brake_mps2.resize(n_);
  for (int k = 0; k <= n_; ++k) {
    r.v_mps[k] = x[v_index(i, k)];
    r.t_s[k] = x[t_index(i, k)];
    if (k == n_) break;
    r.traction_mps2[k] = x[f_index(i, k)];
    r.brake_mps2[k] = x[b_index(i, k)];
    r.energy += r.traction_mps2[k] * dx_[k];
  }
  for (int node : signal_node_) {
    r.clearance_s.push_back(r.t_s[node]);
    r.signal_speed_mps.push_back(r.v_mps[node]);
  }
  return r;
}

}  // namespace ttsep::reference
