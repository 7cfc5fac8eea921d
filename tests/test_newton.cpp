// The Newton solve's storage: the dense LU of short chains' Jacobians (against Eigen's
// FullPivLU, whose pivots and rank test it keeps), and the workspace a warm start carries to
// the next solve (its answers do not depend on what earlier solves left in it, also when
// several solves start from copies of one warm start at once, nor on whether the storage of
// a carried factorisation was refilled); the residual's shared speed
// conversions against block-by-block trajectories.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "inner/block_model.hpp"
#include "inner/dense_lu.hpp"
#include "inner/single_train_solver.hpp"
#include "random_blocks.hpp"

namespace ttsep {
namespace {

detail::BandMatrix random_band(int n, std::mt19937_64& rng, Eigen::MatrixXd& dense) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  detail::BandMatrix a;
  a.reset(n);
  dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - 3); j <= std::min(n - 1, i + 3); ++j) {
      const double v = u(rng);
      a.add(i, j, v);
      dense(i, j) = v;
    }
  }
  return a;
}

TEST(DenseLU, SolvesAsEigenFullPivLU) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 1; n <= 48; ++n) {
    Eigen::MatrixXd dense;
    const detail::BandMatrix a = random_band(n, rng, dense);
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&]() { return u(rng); });
    detail::DenseLU lu;
    const Eigen::FullPivLU<Eigen::MatrixXd> ref(dense);
    ASSERT_EQ(lu.factorize(a), ref.isInvertible()) << n;
    if (!ref.isInvertible()) continue;
    Eigen::VectorXd x = b;
    lu.solve(x);
    const Eigen::VectorXd x_ref = ref.solve(b);
    const double cond = dense.norm() * dense.inverse().norm();
    EXPECT_LT((x - x_ref).norm(), 1e-14 * cond * x_ref.norm()) << n;
    EXPECT_LT((dense * x - b).norm(), 1e-13 * cond * b.norm()) << n;
  }
}

// The plain algorithm DenseLU implements (full pivoting, the first largest entry in
// column-major order, column sweeps in the solve), written here once more for any n.
bool reference_full_piv_solve(const Eigen::MatrixXd& a, Eigen::VectorXd& b) {
  const int n = static_cast<int>(a.rows());
  Eigen::MatrixXd lu = a;
  std::vector<int> rs(n), cs(n);
  for (int k = 0; k < n; ++k) {
    double biggest = -1.0;
    int pc = k, pr = k;
    for (int c = k; c < n; ++c) {
      double m = -1.0;
      for (int r = k; r < n; ++r) m = std::abs(lu(r, c)) > m ? std::abs(lu(r, c)) : m;
      if (m > biggest) {
        biggest = m;
        pc = c;
      }
    }
    if (!(biggest > 0.0)) return false;
    while (std::abs(lu(pr, pc)) != biggest) ++pr;
    rs[k] = pr;
    cs[k] = pc;
    lu.row(k).swap(lu.row(pr));
    lu.col(k).swap(lu.col(pc));
    for (int r = k + 1; r < n; ++r) lu(r, k) /= lu(k, k);
    for (int c = k + 1; c < n; ++c)
      for (int r = k + 1; r < n; ++r) lu(r, c) -= lu(r, k) * lu(k, c);
  }
  for (int k = 0; k < n; ++k) std::swap(b[k], b[rs[k]]);
  for (int c = 0; c < n; ++c)
    for (int r = c + 1; r < n; ++r) b[r] -= lu(r, c) * b[c];
  for (int c = n - 1; c >= 0; --c) {
    b[c] /= lu(c, c);
    for (int r = 0; r < c; ++r) b[r] -= lu(r, c) * b[c];
  }
  for (int k = n - 1; k >= 0; --k) std::swap(b[k], b[cs[k]]);
  return true;
}

// DenseLU's sizes with their own instantiations (2, 5, 8, 11: chains of one to four blocks)
// and the run-time ones around them give the bits of the plain algorithm.
TEST(DenseLU, EverySizeGivesTheBitsOfThePlainAlgorithm) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 1; n <= 14; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd dense;
      const detail::BandMatrix a = random_band(n, rng, dense);
      const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&]() { return u(rng); });
      detail::DenseLU lu;
      Eigen::VectorXd x = b, x_ref = b;
      const bool ok_ref = reference_full_piv_solve(dense, x_ref);
      ASSERT_EQ(lu.factorize(a), ok_ref) << n;
      if (!ok_ref) continue;
      lu.solve(x);
      for (int i = 0; i < n; ++i)
        EXPECT_EQ(std::memcmp(&x[i], &x_ref[i], sizeof(double)), 0) << n << " " << i;
    }
  }
}

TEST(DenseLU, RefusesWhatFullPivLUFindsSingular) {
  std::mt19937_64 rng(11);
  for (int n = 2; n <= 20; ++n) {
    Eigen::MatrixXd dense;
    detail::BandMatrix a = random_band(n, rng, dense);
    // Row 1 made a multiple of row 0 (within the band: both reach columns 0..3 at most), and
    // a copy with the multiple off by 1e-17 relative (rounding: singular to the rank test)
    // and by 1e-6 (regular).
    for (const double off : {0.0, 1e-17, 1e-6}) {
      detail::BandMatrix c = a;
      Eigen::MatrixXd d = dense;
      for (int j = 0; j <= std::min(n - 1, 3); ++j) {
        const double v = 0.5 * dense(0, j) * (j == 0 ? 1.0 + off : 1.0);
        c.add(1, j, v - dense(1, j));
        d(1, j) = v;
      }
      if (n > 4) {
        c.add(1, 4, -dense(1, 4));
        d(1, 4) = 0.0;
      }
      detail::DenseLU lu;
      EXPECT_EQ(lu.factorize(c), Eigen::FullPivLU<Eigen::MatrixXd>(d).isInvertible())
          << n << " " << off;
    }
  }
  // An entry that is not finite.
  detail::BandMatrix bad;
  bad.reset(2);
  bad.add(0, 0, 1.0);
  bad.add(1, 1, std::nan(""));
  detail::DenseLU lu;
  EXPECT_FALSE(lu.factorize(bad));
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_jet(const detail::Jet& a, const detail::Jet& b) {
  if (!same_bits(a.value(), b.value())) return false;
  for (int s = 0; s < detail::kJetSlots; ++s)
    if (!same_bits(a.derivatives()[s], b.derivatives()[s])) return false;
  return true;
}

// The residual converts each end speed u_b once for the two trajectories and the
// continuity row it enters (BlockModel::SpeedOfUnknown): on random chains of three blocks in
// every shape each position allows, with both exit rules, its trajectories, rows and
// Jacobian equal, bit for bit, those drawn block by block with their own conversions.
TEST(BlockModel, SharedSpeedConversionsChangeNoBit) {
  using namespace detail;
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const SolverTolerances tol;
  const Train tr{3.0, 0.3, 6.75e-3, 0.0, 5e-5};
  const PhaseIntegrals integrals(tr);
  const double v_top = integrals.top_speed_mps();
  int compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::vector<BlockSpec> specs = testing::random_specs(rng, v_top);
    const std::vector<BlockShape> shapes = testing::random_shapes(rng);
    std::vector<double> zv(Unknowns::size_for(3));
    for (double& x : zv) x = 0.05 + 3.0 * u(rng);
    for (int b = 0; b < 2; ++b)  // some end speeds within e^-5 to e^-20 of the top speed
      if (u(rng) < 0.25) zv[Unknowns::index(b, Unknowns::kU)] = 5.0 + 15.0 * u(rng);
    const Unknowns z(zv);
    const BlockModel model(integrals, tol, specs, trial % 2 == 1);
    std::vector<double> f;
    std::vector<BlockTrajectory> traj;
    BandMatrix jac;
    if (!model.residual(z, shapes, f, traj, &jac)) continue;
    ++compared;
    for (int b = 0; b < 3; ++b) {
      const BlockTrajectory t = model.trajectory(b, z, shapes[b]);
      ASSERT_TRUE(t.finite);
      EXPECT_TRUE(same_jet(t.distance_m, traj[b].distance_m)) << trial << " " << b;
      EXPECT_TRUE(same_jet(t.time_s, traj[b].time_s)) << trial << " " << b;
      EXPECT_TRUE(same_jet(t.lambda, traj[b].lambda)) << trial << " " << b;
      EXPECT_TRUE(same_jet(t.mu, traj[b].mu)) << trial << " " << b;
      EXPECT_TRUE(same_bits(t.energy, traj[b].energy)) << trial << " " << b;
      ASSERT_EQ(t.n_pieces, traj[b].n_pieces);
      for (int p = 0; p < t.n_pieces; ++p) {
        EXPECT_TRUE(same_bits(t.pieces[p].v0_mps, traj[b].pieces[p].v0_mps));
        EXPECT_TRUE(same_bits(t.pieces[p].integrals.distance_m, traj[b].pieces[p].integrals.distance_m));
        EXPECT_TRUE(same_bits(t.pieces[p].integrals.time_s, traj[b].pieces[p].integrals.time_s));
      }
      if (b == 2) continue;
      Jet::DerType d_cur, d_next;
      const double row = model.continuity_row(b, traj[b], traj[b + 1], z, shapes[b], &d_cur, &d_next);
      EXPECT_TRUE(same_bits(row, f[Unknowns::index(b, Unknowns::kU)])) << trial << " " << b;
      const int r = Unknowns::index(b, Unknowns::kU), c_out = Unknowns::index(b, Unknowns::kU);
      EXPECT_TRUE(same_bits(jac.at(r, c_out), (0.0 + d_cur[kJetUOut]) + d_next[kJetUIn])) << trial << " " << b;
    }
  }
  EXPECT_GE(compared, 500);
}

// The seed's two trains solved along a chain of moved windows, each from the last strategy
// (whose workspace it reuses): solving the same windows again from the same start after the
// workspace served other windows gives the same answer, bit for bit (nothing an earlier
// solve left in the storage is read).
TEST(SolveWorkspace, WarmAnswersDoNotDependOnTheStorageHistory) {
  const Train tr{3.0, 0.3, 6.75e-3, 0.0, 5e-5};
  const Track tk{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
  const std::vector<double> s{0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0};
  const SingleTrainSolver solver;
  Strategy lead = solver.solve(tr, tk, TimeWindows::leader({s.begin(), s.begin() + 5}));
  Strategy follow = solver.solve(tr, tk, TimeWindows::follower(s));
  ASSERT_TRUE(lead.ok() && follow.ok());
  for (int k = 0; k < 30; ++k) {
    std::vector<double> t = s, other = s;
    t[2] += 5.0 * std::sin(0.7 * k);
    t[3] += 5.0 * std::cos(0.3 * k);
    other[2] -= 4.0;
    other[3] += 4.0;
    for (Strategy* st : {&lead, &follow}) {
      const bool leader = st == &lead;
      auto windows = [&](const std::vector<double>& v) {
        return leader ? TimeWindows::leader({v.begin(), v.begin() + 5}) : TimeWindows::follower(v);
      };
      const WarmStart start = st->warm_start;  // shares the workspace
      const Strategy first = solver.solve(tr, tk, windows(t), start);
      const Strategy between = solver.solve(tr, tk, windows(other), start);
      const Strategy again = solver.solve(tr, tk, windows(t), start);
      ASSERT_TRUE(first.ok() && between.ok() && again.ok()) << k;
      EXPECT_EQ(first.energy, again.energy) << k;
      EXPECT_EQ(first.signal_times_s, again.signal_times_s) << k;
      EXPECT_EQ(first.d_energy_d_latest, again.d_energy_d_latest) << k;
      EXPECT_EQ(first.d_energy_d_earliest, again.d_energy_d_earliest) << k;
      *st = solver.solve(tr, tk, windows(t), st->warm_start);
      EXPECT_EQ(st->energy, first.energy) << k;
    }
  }
}

// A chain of warm solves that drops each strategy once the next one is solved lets the
// workspace refill the storage of the factorisation it hands on (carry_jacobian); the same
// chain keeping every strategy alive makes a new one each time. Both give the same answers,
// bit for bit.
TEST(SolveWorkspace, RefilledCarriedFactorisationsGiveTheSameAnswers) {
  const Train tr{3.0, 0.3, 6.75e-3, 0.0, 5e-5};
  const Track tk{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
  const std::vector<double> s{0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0};
  const SingleTrainSolver solver;
  auto windows = [&](bool leader, int k) {
    std::vector<double> t = s;
    t[2] += 5.0 * std::sin(0.7 * k);
    t[3] += 5.0 * std::cos(0.3 * k);
    return leader ? TimeWindows::leader({t.begin(), t.begin() + 5}) : TimeWindows::follower(t);
  };
  for (const bool leader : {true, false}) {
    Strategy dropped = solver.solve(tr, tk, windows(leader, 0));
    std::vector<Strategy> kept{solver.solve(tr, tk, windows(leader, 0))};
    for (int k = 1; k < 40; ++k) {
      dropped = solver.solve(tr, tk, windows(leader, k), dropped.warm_start);
      kept.push_back(solver.solve(tr, tk, windows(leader, k), kept.back().warm_start));
      const Strategy& a = dropped;
      const Strategy& b = kept.back();
      ASSERT_TRUE(a.ok() && b.ok()) << k;
      EXPECT_EQ(a.energy, b.energy) << k;
      EXPECT_EQ(a.signal_times_s, b.signal_times_s) << k;
      EXPECT_EQ(a.signal_speeds_mps, b.signal_speeds_mps) << k;
      EXPECT_EQ(a.d_energy_d_latest, b.d_energy_d_latest) << k;
      EXPECT_EQ(a.d_energy_d_earliest, b.d_energy_d_earliest) << k;
      EXPECT_EQ(a.newton_iterations, b.newton_iterations) << k;
    }
  }
}

// Solves from copies of one warm start on several threads at once (one of them gets its
// workspace, the others their own): every answer is the sequential one, bit for bit.
TEST(SolveWorkspace, ConcurrentSolvesFromOneWarmStartAgree) {
  const Train tr{3.0, 0.3, 6.75e-3, 0.0, 5e-5};
  const Track tk{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
  const std::vector<double> s{0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0};
  const SingleTrainSolver solver;
  const Strategy base = solver.solve(tr, tk, TimeWindows::follower(s));
  ASSERT_TRUE(base.ok());
  constexpr int kThreads = 4, kSolves = 40;
  auto windows = [&](int k) {
    std::vector<double> t = s;
    t[2] += 3.0 * std::sin(1.3 * k);
    t[3] += 3.0 * std::cos(0.9 * k);
    return TimeWindows::follower(t);
  };
  std::vector<double> sequential(kSolves);
  for (int k = 0; k < kSolves; ++k) sequential[k] = solver.solve(tr, tk, windows(k), base.warm_start).energy;
  std::vector<std::vector<double>> got(kThreads, std::vector<double>(kSolves));
  std::vector<std::thread> pool;
  for (int i = 0; i < kThreads; ++i) {
    pool.emplace_back([&, i]() {
      for (int k = 0; k < kSolves; ++k) got[i][k] = solver.solve(tr, tk, windows(k), base.warm_start).energy;
    });
  }
  for (auto& th : pool) th.join();
  for (int i = 0; i < kThreads; ++i) EXPECT_EQ(got[i], sequential) << i;
}

}  // namespace
}  // namespace ttsep
