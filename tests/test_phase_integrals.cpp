// Closed-form phase integrals, top speed, input validation and the fastest run, each checked
// against an independent computation: adaptive Gauss-Kronrod quadrature of the integrands of
// docs/theory.md §1 (evaluated in long double), and an odeint integration of the equations of
// motion for the fastest run.

#include <gtest/gtest.h>

#include <array>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "expect_close.hpp"
#include "inner/fastest_run.hpp"
#include "inner/phase_integrals.hpp"
#include "inner/time_windows.hpp"
#include "inner/track.hpp"
#include "inner/train.hpp"

namespace ttsep {
namespace {

// "message contains text", printing the message on failure (gtest only, no gmock).
::testing::AssertionResult contains(const std::string& message, const std::string& text) {
  if (message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << message << "\" does not contain \"" << text
                                       << "\"";
}
#define EXPECT_CONTAINS(message, text) EXPECT_TRUE(contains((message), (text)))

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct NamedTrain {
  const char* name;
  Train train;
};

Train make_train(double P, double Q, double r0, double r1, double r2) {
  Train t;
  t.power_w_per_kg = P;
  t.brake_mps2 = Q;
  t.r0_mps2 = r0;
  t.r1_per_s = r1;
  t.r2_per_m = r2;
  return t;
}

// Every shape of Davis resistance the closed forms distinguish.
std::vector<NamedTrain> trains() {
  return {
      {"seed", make_train(3.0, 0.3, 6.75e-3, 0.0, 5e-5)},
      {"r1_and_r2", make_train(2.0, 0.5, 1e-2, 2e-4, 3e-5)},
      {"r2_zero", make_train(1.5, 0.4, 5e-3, 8e-4, 0.0)},
      {"r0_zero", make_train(4.0, 0.6, 0.0, 1e-4, 6e-5)},
      {"pure_quadratic", make_train(2.5, 0.35, 0.0, 0.0, 8e-5)},
      {"pure_linear", make_train(1.0, 0.2, 0.0, 1e-3, 0.0)},
      {"nearly_constant", make_train(0.8, 0.25, 3e-2, 1e-6, 1e-7)},
      {"tiny_r2", make_train(3.0, 0.3, 1e-2, 5e-4, 1e-12)},
      {"coast_double_root", make_train(3.0, 0.3, 1e-2, 2e-3, 1e-4)},  // r1^2 = 4 r0 r2
      {"strong_linear", make_train(5.0, 1.0, 1e-3, 1e-2, 1e-5)},
      {"weak_freight", make_train(0.4, 0.15, 1.2e-2, 3e-4, 2e-5)},
  };
}

// Adaptive 61-point Gauss-Kronrod in long double (the integrands' own rounding, e.g. P - phi(v)
// near the top speed, would otherwise dominate the comparison).  The interval is mapped to
// [-1, 1] first: Boost 1.74 compares the unscaled error estimate with the scaled tolerance, so
// short intervals would otherwise be bisected to the maximum depth.
double quad(const std::function<long double(long double)>& f, double a, double b) {
  if (a == b) return 0.0;
  const long double mid = 0.5L * (static_cast<long double>(a) + b);
  const long double half = 0.5L * (static_cast<long double>(b) - a);
  auto g = [&](long double t) { return f(mid + half * t) * half; };
  long double error = 0;
  const long double value =
      boost::math::quadrature::gauss_kronrod<long double, 61>::integrate(g, -1.0L, 1.0L, 18,
                                                                         1e-17L, &error);
  return static_cast<double>(value);
}

struct Reference {
  const Train& t;
  long double r(long double v) const {
    return static_cast<long double>(t.r0_mps2) +
           v * (static_cast<long double>(t.r1_per_s) + static_cast<long double>(t.r2_per_m) * v);
  }
  long double margin(long double v) const {  // P - phi(v)
    return static_cast<long double>(t.power_w_per_kg) - v * r(v);
  }
  double power_distance(double a, double b) const {
    return quad([this](long double v) { return v * v / margin(v); }, a, b);
  }
  double power_time(double a, double b) const {
    return quad([this](long double v) { return v / margin(v); }, a, b);
  }
  double coast_distance(double a, double b) const {  // speed falls from a to b
    return quad([this](long double v) { return v / r(v); }, b, a);
  }
  double coast_time(double a, double b) const {
    return quad([this](long double v) { return 1.0L / r(v); }, b, a);
  }
  double brake_distance(double a, double b) const {
    const long double Q = t.brake_mps2;
    return quad([this, Q](long double v) { return v / (Q + r(v)); }, b, a);
  }
  double brake_time(double a, double b) const {
    const long double Q = t.brake_mps2;
    return quad([this, Q](long double v) { return 1.0L / (Q + r(v)); }, b, a);
  }
};

// Speeds as fractions of the top speed: 0, tiny, both sides of the series thresholds (1/8),
// mid range and close to the top speed.
const std::vector<double> kFractions = {0.0,   1e-4, 0.003, 0.05, 0.124, 0.126, 0.2,
                                        0.37,  0.5,  0.8,   0.95, 0.99,  0.999};

// Speed pairs (lo < hi): all pairs of the fractions, and short intervals around each.
std::vector<std::pair<double, double>> speed_pairs(double v_top) {
  std::vector<std::pair<double, double>> pairs;
  for (std::size_t i = 0; i < kFractions.size(); ++i) {
    for (std::size_t j = i + 1; j < kFractions.size(); ++j) {
      pairs.emplace_back(kFractions[i] * v_top, kFractions[j] * v_top);
    }
    const double v = kFractions[i] * v_top;
    if (v > 0.0) {
      pairs.emplace_back(v, v * (1.0 + 1e-9));
      pairs.emplace_back(v * (1.0 - 1e-6), v);
      pairs.emplace_back(v, v * (1.0 + 1e-3));
    }
  }
  return pairs;
}

constexpr double kRel = 1e-12;

// ---------------------------------------------------------------------------------------------
// Train

TEST(Train, TopSpeedSolvesPhiEqualsPower) {
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const double v = train.top_speed_mps();
    ASSERT_TRUE(std::isfinite(v) && v > 0.0);
    EXPECT_CLOSE(train.phi(v), train.power_w_per_kg, 1e-14);
    // No other double is closer: the neighbours bracket the root.
    const long double P = train.power_w_per_kg;
    auto residual = [&](double w) {
      const long double lw = w;
      return lw * (train.r0_mps2 + lw * (train.r1_per_s + lw * train.r2_per_m)) - P;
    };
    EXPECT_LE(residual(std::nextafter(v, 0.0)), 0.0L);
    EXPECT_GE(residual(std::nextafter(v, kInf)), 0.0L);
  }
}

TEST(Train, TopSpeedOfSeedTrain) {
  const Train seed;  // defaults are the seed train
  const double v = seed.top_speed_mps();
  // 5e-5 v^3 + 6.75e-3 v = 3
  EXPECT_CLOSE(5e-5 * v * v * v + 6.75e-3 * v, 3.0, 1e-15);
  EXPECT_GT(v, 37.0);
  EXPECT_LT(v, 39.0);
}

TEST(Train, TopSpeedOfInvalidTrainIsNaN) {
  Train t;
  t.power_w_per_kg = -1.0;
  EXPECT_TRUE(std::isnan(t.top_speed_mps()));
}

TEST(Train, ValidateAcceptsGoodTrains) {
  for (const auto& [name, train] : trains()) EXPECT_EQ(train.validate(), "") << name;
}

TEST(Train, ValidateNamesFieldAndValue) {
  Train t;
  t.power_w_per_kg = -1.0;
  EXPECT_CONTAINS(t.validate("leader"), "leader.power = -1");
  t = Train();
  t.power_w_per_kg = kInf;
  EXPECT_CONTAINS(t.validate(), "train.power = inf");
  t = Train();
  t.brake_mps2 = 0.0;
  EXPECT_CONTAINS(t.validate(), "train.brake = 0");
  t = Train();
  t.brake_mps2 = kNaN;
  EXPECT_CONTAINS(t.validate("follower"), "follower.brake = nan");
  t = Train();
  t.r0_mps2 = -0.5;
  EXPECT_CONTAINS(t.validate(), "train.resistance[0] = -0.5");
  t = Train();
  t.r1_per_s = kNaN;
  EXPECT_CONTAINS(t.validate(), "train.resistance[1] = nan");
  t = Train();
  t.r2_per_m = -2e-5;
  EXPECT_CONTAINS(t.validate(), "train.resistance[2] = -2e-05");
  t = Train();
  t.r1_per_s = 0.0;
  t.r2_per_m = 0.0;
  const std::string message = t.validate();
  EXPECT_CONTAINS(message, "train.resistance[1]");
  EXPECT_CONTAINS(message, "train.resistance[2]");
  EXPECT_CONTAINS(message, "> 0");
}

// ---------------------------------------------------------------------------------------------
// Track

TEST(Track, ValidateAcceptsSeedTrack) {
  const Track track{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
  EXPECT_EQ(track.validate(), "");
  EXPECT_EQ(track.n_sections(), 4);
  EXPECT_EQ(track.length_m(), 144000.0);
}

TEST(Track, ValidateNamesIndexAndValues) {
  EXPECT_CONTAINS(Track{{0.0}}.validate(), "track.signals");
  EXPECT_CONTAINS(Track{{0.0}}.validate(), "at least 2");
  EXPECT_CONTAINS(Track{{}}.validate(), "at least 2");
  EXPECT_CONTAINS((Track{{0.0, kNaN, 5.0}}.validate()), "track.signals[1] = nan");
  EXPECT_CONTAINS((Track{{0.0, 10.0, kInf}}.validate()), "track.signals[2] = inf");
  EXPECT_CONTAINS((Track{{5.0, 10.0}}.validate()), "track.signals[0] = 5");
  EXPECT_EQ((Track{{0.0, 20000.0, 84000.0, 84000.0, 144000.0}}.validate()),
            "track.signals[3] = 84000 is not greater than track.signals[2] = 84000");
  EXPECT_CONTAINS((Track{{0.0, 20000.0, 10000.0}}.validate("route")), "route[2] = 10000 is not greater than route[1] = 20000");
}

TEST(Track, ProfilesAreLookedUpAndValidated) {
  Track t{{0.0, 1000.0, 3000.0}};
  EXPECT_TRUE(t.is_level());
  EXPECT_FALSE(t.has_speed_limits());
  EXPECT_EQ(t.permille_at(500.0), 0.0);
  EXPECT_EQ(t.speed_limit_mps_at(500.0), kInf);
  t.gradients = {{0.0, 0.0}, {800.0, 5.0}, {2000.0, -3.0}};
  t.speed_limits = {{0.0, kInf}, {1500.0, 25.0}};
  EXPECT_EQ(t.validate(), "");
  EXPECT_FALSE(t.is_level());
  EXPECT_TRUE(t.has_speed_limits());
  EXPECT_EQ(t.permille_at(799.0), 0.0);
  EXPECT_EQ(t.permille_at(800.0), 5.0);  // a change holds from its position on
  EXPECT_EQ(t.permille_at(2999.0), -3.0);
  EXPECT_EQ(t.speed_limit_mps_at(1499.0), kInf);
  EXPECT_EQ(t.speed_limit_mps_at(1500.0), 25.0);

  auto with_gradients = [&](std::vector<GradientChange> g) {
    Track u{{0.0, 1000.0, 3000.0}};
    u.gradients = std::move(g);
    return u.validate();
  };
  EXPECT_CONTAINS(with_gradients({{100.0, 1.0}}), "track.gradient[0] position = 100");
  EXPECT_CONTAINS(with_gradients({{0.0, 1.0}, {500.0, 2.0}, {400.0, 1.0}}),
                  "track.gradient[2] position = 400 is not greater");
  EXPECT_CONTAINS(with_gradients({{0.0, 1.0}, {3000.0, 2.0}}), "outside the line");
  EXPECT_CONTAINS(with_gradients({{0.0, kNaN}}), "track.gradient[0] per mille = nan");
  EXPECT_CONTAINS(with_gradients({{0.0, 1200.0}}), "per mille = 1200");
  Track u{{0.0, 1000.0}};
  u.speed_limits = {{0.0, -5.0}};
  EXPECT_CONTAINS(u.validate(), "track.speed_limit[0] = -5 m/s: must be > 0");
  u.speed_limits = {{0.0, kNaN}};
  EXPECT_CONTAINS(u.validate(), "track.speed_limit[0] = nan");
}

TEST(Train, RealTrainFieldsAreValidated) {
  Train train;
  EXPECT_TRUE(train.is_power_limited_only());
  EXPECT_TRUE(std::isnan(train.energy_kwh(1000.0)));  // no mass given
  train.mass_kg = 360000.0;
  train.rotating_mass_factor = 0.08;
  // 1 J per kg of effective mass is m (1 + rho) J for the train.
  EXPECT_DOUBLE_EQ(train.energy_kwh(3.6e6), 360000.0 * 1.08);
  // A 10 per mille climb decelerates by g/100 per unit of static mass, less per effective mass.
  EXPECT_DOUBLE_EQ(train.gradient_accel_mps2(10.0), -9.81 * 10.0 / 1080.0);
  train.force_limit_mps2 = -1.0;
  EXPECT_CONTAINS(train.validate(), "train.max_force = -1");
  train.force_limit_mps2 = 0.8;
  EXPECT_FALSE(train.is_power_limited_only());
  train.max_speed_mps = 0.0;
  EXPECT_CONTAINS(train.validate(), "train.max_speed = 0");
  train.max_speed_mps = 40.0;
  train.rotating_mass_factor = kNaN;
  EXPECT_CONTAINS(train.validate(), "train.rho = nan");
  train.rotating_mass_factor = 0.1;
  train.mass_kg = -1.0;
  EXPECT_CONTAINS(train.validate(), "train.mass = -1");
  train.mass_kg = 1.0;
  EXPECT_EQ(train.validate(), "");
}

// ---------------------------------------------------------------------------------------------
// TimeWindows

TEST(TimeWindows, BoundKindNames) {
  EXPECT_STREQ(to_string(BoundKind::kEarliest), "earliest");
  EXPECT_STREQ(to_string(BoundKind::kLatest), "latest");
  EXPECT_STREQ(to_string(BoundKind::kArrival), "arrival");
}

TEST(TimeWindows, Unconstrained) {
  const auto w = TimeWindows::unconstrained(4, 100.0, 7300.0);
  EXPECT_EQ(w.depart_s, 100.0);
  EXPECT_EQ(w.arrive_s, 7300.0);
  ASSERT_EQ(w.earliest_s.size(), 5u);
  ASSERT_EQ(w.latest_s.size(), 5u);
  for (int j = 0; j <= 4; ++j) {
    EXPECT_FALSE(w.has_earliest(j));
    EXPECT_FALSE(w.has_latest(j));
  }
  EXPECT_EQ(w.validate(4), "");
}

TEST(TimeWindows, LeaderOfSeed) {
  const std::vector<double> s = {0.0, 1200.0, 3600.0, 6000.0, 7200.0};
  const auto w = TimeWindows::leader(s);
  EXPECT_EQ(w.depart_s, 0.0);
  EXPECT_EQ(w.arrive_s, 7200.0);
  ASSERT_EQ(w.latest_s.size(), 5u);
  ASSERT_EQ(w.earliest_s.size(), 5u);
  for (int j = 1; j <= 3; ++j) {
    EXPECT_EQ(w.latest_s[j], s[j]);
    EXPECT_FALSE(w.has_earliest(j));
  }
  EXPECT_FALSE(w.has_latest(0));
  EXPECT_FALSE(w.has_latest(4));
  EXPECT_EQ(w.validate(4), "");
}

TEST(TimeWindows, FollowerOfSeed) {
  const std::vector<double> s = {0.0, 1200.0, 3600.0, 6000.0, 7200.0, 8400.0};
  const auto w = TimeWindows::follower(s);
  EXPECT_EQ(w.depart_s, 1200.0);
  EXPECT_EQ(w.arrive_s, 8400.0);
  ASSERT_EQ(w.earliest_s.size(), 5u);
  ASSERT_EQ(w.latest_s.size(), 5u);
  for (int j = 1; j <= 3; ++j) {
    EXPECT_EQ(w.earliest_s[j], s[j + 1]);
    EXPECT_FALSE(w.has_latest(j));
  }
  EXPECT_FALSE(w.has_earliest(0));
  EXPECT_FALSE(w.has_earliest(4));
  EXPECT_EQ(w.validate(4), "");
}

TEST(TimeWindows, ValidateNamesFieldIndexAndValue) {
  auto w = TimeWindows::unconstrained(4, 0.0, 7200.0);
  EXPECT_CONTAINS(w.validate(3), "windows.earliest_s");
  EXPECT_CONTAINS(w.validate(3), "size 5");
  w.latest_s[2] = kNaN;
  EXPECT_CONTAINS(w.validate(4), "windows.latest_s[2] = nan");
  w = TimeWindows::unconstrained(4, 0.0, 7200.0);
  w.earliest_s[1] = kNaN;
  EXPECT_CONTAINS(w.validate(4, "leader.windows"), "leader.windows.earliest_s[1] = nan");
  w = TimeWindows::unconstrained(4, 0.0, 7200.0);
  w.earliest_s[3] = 500.0;
  w.latest_s[3] = 400.0;
  EXPECT_CONTAINS(w.validate(4), "windows.earliest_s[3] = 500");
  EXPECT_CONTAINS(w.validate(4), "windows.latest_s[3] = 400");
  w = TimeWindows::unconstrained(4, 0.0, 7200.0);
  w.depart_s = kNaN;
  EXPECT_CONTAINS(w.validate(4), "windows.depart_s = nan");
  w = TimeWindows::unconstrained(4, 0.0, 7200.0);
  w.arrive_s = kInf;
  EXPECT_CONTAINS(w.validate(4), "windows.arrive_s = inf");
  w = TimeWindows::unconstrained(4, 100.0, 100.0);
  EXPECT_CONTAINS(w.validate(4), "windows.arrive_s = 100");
  EXPECT_CONTAINS(w.validate(4), "windows.depart_s = 100");
  w = TimeWindows::unconstrained(4, 0.0, 7200.0);
  w.latest_s.pop_back();
  EXPECT_CONTAINS(w.validate(4), "windows.latest_s");
  // Entries 0 and n are ignored.
  w = TimeWindows::unconstrained(4, 0.0, 7200.0);
  w.earliest_s[0] = kNaN;
  w.latest_s[4] = kNaN;
  EXPECT_EQ(w.validate(4), "");
}

// ---------------------------------------------------------------------------------------------
// PhaseIntegrals

TEST(PhaseIntegrals, FactorisationOfPowerMargin) {
  // P - phi(v) = (v_top - v)(c2 v^2 + c1 v + c0), checked through the power integrand itself
  // at a speed where P - phi is well conditioned.
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const double vt = train.top_speed_mps();
    const double c2 = train.r2_per_m, c1 = train.r1_per_s + train.r2_per_m * vt;
    const double c0 = train.r0_mps2 + train.r1_per_s * vt + train.r2_per_m * vt * vt;
    for (double f : {0.0, 0.1, 0.5, 0.9}) {
      const double v = f * vt;
      EXPECT_CLOSE((vt - v) * (c2 * v * v + c1 * v + c0), train.power_w_per_kg - train.phi(v),
                   1e-14);
    }
  }
}

// Within a hair of the top speed P - phi(v) computed from a rounded v is all rounding error;
// from the exact gap it keeps full relative accuracy. Reference: P - phi(v_top - gap) in
// 113-bit arithmetic (v_top - gap is exact there), with the double v_top the gap refers to.
TEST(PhaseIntegrals, PowerMarginFromTheExactGap) {
  using Quad = boost::multiprecision::cpp_bin_float_quad;
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const PhaseIntegrals integrals(train);
    const double vt = integrals.top_speed_mps();
    for (double rel : {0.3, 1e-3, 1e-8, 1e-12}) {
      const double gap = rel * vt;
      const Quad v = Quad(vt) - Quad(gap);
      const Quad phi = v * (Quad(train.r0_mps2) + v * (Quad(train.r1_per_s) + v * Quad(train.r2_per_m)));
      const double reference = static_cast<double>(Quad(train.power_w_per_kg) - phi);
      const double log_gap = std::log(gap + integrals.top_speed_low_mps());
      EXPECT_CLOSE(integrals.power_margin_log_gap(vt - gap, log_gap), reference, 1e-12) << rel;
    }
  }
}

// Ends given by the logs of their true gaps: where a double gap still resolves the end, the
// same integrals as with that gap; beyond, the asymptote of the test below holds exactly:
// distance A ln 2 and time (A / v_top) ln 2 between the true gaps e^-s and e^-(s + ln 2).
TEST(PhaseIntegrals, PowerWithLogGapsReachesBeyondADouble) {
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const PhaseIntegrals integrals(train);
    const double vt = integrals.top_speed_mps(), lo = integrals.top_speed_low_mps();
    const double v0 = 0.3 * vt;
    for (double rel : {0.5, 1e-3, 1e-8}) {
      const double g = rel * vt;
      const auto by_gap = integrals.power(v0, vt - g, -1.0, g);
      const auto by_log = integrals.power_log_gap(v0, vt - g, kNaN, std::log(g + lo));
      EXPECT_CLOSE(by_log.distance_m, by_gap.distance_m, 1e-13) << rel;
      EXPECT_CLOSE(by_log.time_s, by_gap.time_s, 1e-13) << rel;
      // Both ends known by their logs.
      const auto both = integrals.power_log_gap(0.8 * vt, vt - g, std::log(0.2 * vt + lo),
                                                std::log(g + lo));
      EXPECT_CLOSE(both.distance_m, integrals.power(0.8 * vt, vt - g, -1.0, g).distance_m, 1e-12)
          << rel;
    }
    const double slope = train.phi_slope(vt);
    for (double s : {40.0, 100.0, 300.0}) {
      const double log_top = integrals.log_top_speed();
      const auto near = integrals.power_log_gap(v0, vt, kNaN, log_top - s);
      const auto nearer = integrals.power_log_gap(v0, vt, kNaN, log_top - s - std::log(2.0));
      EXPECT_CLOSE(nearer.distance_m - near.distance_m, vt * vt / slope * std::log(2.0), 1e-9) << s;
      EXPECT_CLOSE(nearer.time_s - near.time_s, vt / slope * std::log(2.0), 1e-9) << s;
    }
  }
}

TEST(PhaseIntegrals, PowerMatchesQuadrature) {
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const PhaseIntegrals pi(train);
    const Reference ref{train};
    for (const auto& [a, b] : speed_pairs(pi.top_speed_mps())) {
      SCOPED_TRACE(::testing::Message() << "v0 = " << a << ", v1 = " << b);
      const auto arc = pi.power(a, b);
      EXPECT_CLOSE(arc.distance_m, ref.power_distance(a, b), kRel);
      EXPECT_CLOSE(arc.time_s, ref.power_time(a, b), kRel);
      EXPECT_CLOSE(arc.energy, train.power_w_per_kg * arc.time_s, 1e-15);
    }
  }
}

TEST(PhaseIntegrals, CoastMatchesQuadrature) {
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const PhaseIntegrals pi(train);
    const Reference ref{train};
    for (const auto& [lo, hi] : speed_pairs(1.4 * pi.top_speed_mps())) {
      SCOPED_TRACE(::testing::Message() << "v0 = " << hi << ", v1 = " << lo);
      const auto arc = pi.coast(hi, lo);
      EXPECT_EQ(arc.energy, 0.0);
      // With r0 = 0 the time integral diverges at v = 0 (and with r0 = r1 = 0 also distance).
      if (lo == 0.0 && train.r0_mps2 == 0.0) {
        EXPECT_EQ(arc.time_s, kInf);
        if (train.r1_per_s == 0.0) continue;
      } else {
        EXPECT_CLOSE(arc.time_s, ref.coast_time(hi, lo), kRel);
      }
      EXPECT_CLOSE(arc.distance_m, ref.coast_distance(hi, lo), kRel);
    }
  }
}

TEST(PhaseIntegrals, BrakeMatchesQuadrature) {
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const PhaseIntegrals pi(train);
    const Reference ref{train};
    for (const auto& [lo, hi] : speed_pairs(1.4 * pi.top_speed_mps())) {
      SCOPED_TRACE(::testing::Message() << "v0 = " << hi << ", v1 = " << lo);
      const auto arc = pi.brake(hi, lo);
      EXPECT_CLOSE(arc.distance_m, ref.brake_distance(hi, lo), kRel);
      EXPECT_CLOSE(arc.time_s, ref.brake_time(hi, lo), kRel);
      EXPECT_EQ(arc.energy, 0.0);
    }
  }
}

TEST(PhaseIntegrals, ShortIntervalsKeepRelativeAccuracy) {
  // For a tiny interval the integral is h * integrand(midpoint) to O(h^3): relative error
  // (h/d)^2/12 for a pole at distance d, < 1e-13 even at 0.999 v_top.
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const PhaseIntegrals pi(train);
    const double vt = pi.top_speed_mps();
    const double Q = train.brake_mps2;
    for (double f : {1e-3, 0.1, 0.125, 0.3, 0.9, 0.999}) {
      const double v = f * vt, w = v * (1.0 + 1e-9);
      const double h = w - v, m = v + 0.5 * h;  // h exact: the interval actually integrated
      const double margin = static_cast<double>(Reference{train}.margin(m));
      EXPECT_CLOSE(pi.power(v, w).distance_m, h * m * m / margin, 1e-12);
      EXPECT_CLOSE(pi.power(v, w).time_s, h * m / margin, 1e-12);
      EXPECT_CLOSE(pi.coast(w, v).distance_m, h * m / train.resistance(m), 1e-12);
      EXPECT_CLOSE(pi.coast(w, v).time_s, h / train.resistance(m), 1e-12);
      EXPECT_CLOSE(pi.brake(w, v).distance_m, h * m / (Q + train.resistance(m)), 1e-12);
      EXPECT_CLOSE(pi.brake(w, v).time_s, h / (Q + train.resistance(m)), 1e-12);
    }
  }
}

// A coast's or brake's distance and time share the log/atan form's reciprocal integral
// (RationalIntegral::with_reciprocal): the same bits as the two integrals computed apart,
// in every form and range, either direction.
TEST(PhaseIntegrals, CoastAndBrakeShareTheirReciprocalIntegralBitForBit) {
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (a != a && b != b); };
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const double Q = train.brake_mps2;
    for (const double c0 : {train.r0_mps2, train.r0_mps2 + Q}) {
      const auto ri = detail::RationalIntegral::make(
          detail::Quadratic::make(train.r2_per_m, train.r1_per_s, c0), 1.0, 0.0);
      for (const auto& [lo, hi] : speed_pairs(1.4 * train.top_speed_mps())) {
        for (const auto& [a, b] : {std::pair{lo, hi}, std::pair{hi, lo}}) {
          double x = 0.0, t = 0.0;
          ri.with_reciprocal(a, b, x, t);
          const double t_apart = b < a ? -ri.q.reciprocal_integral(b, a) : ri.q.reciprocal_integral(a, b);
          EXPECT_TRUE(same(x, ri(a, b))) << a << " " << b;
          EXPECT_TRUE(same(t, t_apart)) << a << " " << b;
        }
      }
    }
  }
}

TEST(PhaseIntegrals, SwappingLimitsNegates) {
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const PhaseIntegrals pi(train);
    const double vt = pi.top_speed_mps();
    for (const auto& [a, b] : speed_pairs(vt)) {
      if (a == 0.0) continue;  // coast time may diverge at 0
      const auto p = pi.power(a, b), pr = pi.power(b, a);
      EXPECT_EQ(pr.distance_m, -p.distance_m);
      EXPECT_EQ(pr.time_s, -p.time_s);
      EXPECT_EQ(pr.energy, -p.energy);
      EXPECT_GT(p.distance_m, 0.0);
      // Coast and brake run from v0 down to v1: positive when v0 > v1.
      const auto c = pi.coast(b, a), cr = pi.coast(a, b);
      EXPECT_GT(c.distance_m, 0.0);
      EXPECT_GT(c.time_s, 0.0);
      EXPECT_EQ(cr.distance_m, -c.distance_m);
      EXPECT_EQ(cr.time_s, -c.time_s);
      const auto k = pi.brake(b, a), kr = pi.brake(a, b);
      EXPECT_GT(k.distance_m, 0.0);
      EXPECT_GT(k.time_s, 0.0);
      EXPECT_EQ(kr.distance_m, -k.distance_m);
      EXPECT_EQ(kr.time_s, -k.time_s);
    }
    EXPECT_EQ(pi.power(0.3 * vt, 0.3 * vt).distance_m, 0.0);
    EXPECT_EQ(pi.coast(0.3 * vt, 0.3 * vt).time_s, 0.0);
    EXPECT_EQ(pi.brake(0.3 * vt, 0.3 * vt).distance_m, 0.0);
  }
}

TEST(PhaseIntegrals, AdditiveAcrossSeriesThresholds) {
  // The closed forms switch between Taylor series and partial fractions at v_top/8 and at an
  // eighth of the nearest root of the quadratic; splitting an interval anywhere must add up.
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const PhaseIntegrals pi(train);
    const double vt = pi.top_speed_mps();
    for (double split : {0.01, 0.1, 0.125, 0.13, 0.2, 0.5, 0.9}) {
      const double a = 0.0, s = split * vt, b = 0.95 * vt;
      EXPECT_CLOSE(pi.power(a, s).distance_m + pi.power(s, b).distance_m,
                   pi.power(a, b).distance_m, 1e-14);
      EXPECT_CLOSE(pi.power(a, s).time_s + pi.power(s, b).time_s, pi.power(a, b).time_s, 1e-14);
      EXPECT_CLOSE(pi.brake(b, s).distance_m + pi.brake(s, a).distance_m,
                   pi.brake(b, a).distance_m, 1e-14);
      EXPECT_CLOSE(pi.brake(b, s).time_s + pi.brake(s, a).time_s, pi.brake(b, a).time_s, 1e-14);
      const double c = 0.02 * vt;
      EXPECT_CLOSE(pi.coast(b, s).distance_m + pi.coast(s, c).distance_m,
                   pi.coast(b, c).distance_m, 1e-14);
      EXPECT_CLOSE(pi.coast(b, s).time_s + pi.coast(s, c).time_s, pi.coast(b, c).time_s, 1e-14);
    }
  }
}

TEST(PhaseIntegrals, ContinuousInDegenerateCoefficients) {
  // r2 -> 0 (the quadratic becomes linear) and the discriminant of r(v) passing through 0.
  const Train linear = make_train(1.5, 0.4, 5e-3, 8e-4, 0.0);
  Train almost = linear;
  almost.r2_per_m = 1e-16;
  const PhaseIntegrals pl(linear), pa(almost);
  for (double v : {0.5, 5.0, 20.0}) {
    EXPECT_CLOSE(pa.coast(v + 10.0, v).distance_m, pl.coast(v + 10.0, v).distance_m, 1e-10);
    EXPECT_CLOSE(pa.coast(v + 10.0, v).time_s, pl.coast(v + 10.0, v).time_s, 1e-10);
    EXPECT_CLOSE(pa.brake(v + 10.0, v).distance_m, pl.brake(v + 10.0, v).distance_m, 1e-10);
  }
  const double vt = pl.top_speed_mps();
  EXPECT_CLOSE(pa.power(0.0, 0.9 * vt).distance_m, pl.power(0.0, 0.9 * vt).distance_m, 1e-10);
  // r1^2 = 4 r0 r2 (double root of r), and just either side of it.
  for (double eps : {-1e-9, 0.0, 1e-9}) {
    const Train t = make_train(3.0, 0.3, 1e-2, 2e-3 * (1.0 + eps), 1e-4);
    const PhaseIntegrals pi(t);
    const Reference ref{t};
    EXPECT_CLOSE(pi.coast(30.0, 2.0).distance_m, ref.coast_distance(30.0, 2.0), kRel);
    EXPECT_CLOSE(pi.coast(30.0, 2.0).time_s, ref.coast_time(30.0, 2.0), kRel);
  }
}

TEST(PhaseIntegrals, DivergesAtTopSpeed) {
  const PhaseIntegrals pi{Train{}};
  const double vt = pi.top_speed_mps();
  // Within an ulp of the top speed the distance is finite but enormous, never negative.
  const double near = std::nextafter(vt, 0.0);
  EXPECT_GT(pi.power(0.0, near).distance_m, pi.power(0.0, 0.999999 * vt).distance_m);
  EXPECT_TRUE(std::isnan(pi.power(0.0, kNaN).distance_m));
  EXPECT_TRUE(std::isnan(pi.coast(kNaN, 1.0).time_s));
}

TEST(PhaseIntegrals, Hold) {
  const Train train;
  const PhaseIntegrals pi(train);
  const auto arc = pi.hold(20.0, 1000.0);
  EXPECT_EQ(arc.distance_m, 1000.0);
  EXPECT_CLOSE(arc.time_s, 50.0, 1e-15);
  EXPECT_CLOSE(arc.energy, train.resistance(20.0) * 1000.0, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// FastestRun, against odeint.

using State = std::array<double, 2>;

// Full power in time from (nearly) rest: x' = v, v' = P/v - r(v).  Near t = 0, v = sqrt(2 P t).
// Integrates until x reaches each target and returns (time, speed) there.
struct PowerOde {
  const Train& train;
  double tol;

  std::pair<double, double> at(double x_target) const {
    namespace ode = boost::numeric::odeint;
    const double P = train.power_w_per_kg;
    auto rhs = [this, P](const State& s, State& d, double) {
      d[0] = s[1];
      d[1] = P / s[1] - train.resistance(s[1]);
    };
    const double t0 = 1e-10;
    State s = {0.0, std::sqrt(2.0 * P * t0)};  // x(t0) ~ 1e-15 m: negligible
    auto stepper = ode::make_dense_output(tol, tol, ode::runge_kutta_dopri5<State>());
    stepper.initialize(s, t0, 1e-11);
    while (stepper.current_state()[0] < x_target) stepper.do_step(rhs);
    return locate(stepper, x_target);
  }

  template <class Stepper>
  static std::pair<double, double> locate(const Stepper& stepper, double x_target) {
    double lo = stepper.previous_time(), hi = stepper.current_time();
    State s;
    for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      stepper.calc_state(mid, s);
      (s[0] < x_target ? lo : hi) = mid;
    }
    stepper.calc_state(hi, s);
    return {hi, s[1]};
  }
};

// Full brake in reverse time from rest at the end: d' = v (distance to go), v' = Q + r(v).
// Returns (time to go, speed) at distance to go d.
struct BrakeOde {
  const Train& train;
  double tol;

  std::pair<double, double> at(double d_target) const {
    namespace ode = boost::numeric::odeint;
    const double Q = train.brake_mps2;
    auto rhs = [this, Q](const State& s, State& d, double) {
      d[0] = s[1];
      d[1] = Q + train.resistance(s[1]);
    };
    if (d_target <= 0.0) return {0.0, 0.0};
    State s = {0.0, 0.0};
    auto stepper = ode::make_dense_output(tol, tol, ode::runge_kutta_dopri5<State>());
    stepper.initialize(s, 0.0, 1e-3);
    while (stepper.current_state()[0] < d_target) stepper.do_step(rhs);
    return PowerOde::locate(stepper, d_target);
  }
};

struct OdeFastestRun {
  double switch_position;
  double switch_speed;
  std::vector<double> times;
  std::vector<double> speeds;
};

OdeFastestRun ode_fastest_run(const Train& train, const Track& track, double tol) {
  const PowerOde power{train, tol};
  const BrakeOde brake{train, tol};
  const double X = track.length_m();
  // Switch where the power curve meets the brake curve: v_p(x) - v_b(X - x) increases in x.
  auto gap = [&](double x) { return power.at(x).second - brake.at(X - x).second; };
  std::uintmax_t max_iter = 100;
  const auto bracket = boost::math::tools::toms748_solve(
      gap, 1e-3 * X, X, boost::math::tools::eps_tolerance<double>(50), max_iter);
  const double xs = 0.5 * (bracket.first + bracket.second);
  const auto [ts, vs] = power.at(xs);
  const double tau_s = brake.at(X - xs).first;
  OdeFastestRun run{xs, vs, {}, {}};
  for (double x : track.signals_m) {
    if (x == 0.0) {
      run.times.push_back(0.0);
      run.speeds.push_back(0.0);
    } else if (x <= xs) {
      const auto [t, v] = power.at(x);
      run.times.push_back(t);
      run.speeds.push_back(v);
    } else {
      const auto [tau, v] = brake.at(X - x);
      run.times.push_back(ts + tau_s - tau);
      run.speeds.push_back(v);
    }
  }
  return run;
}

TEST(FastestRun, SeedTrackMatchesOdeint) {
  const Train train;  // the seed train
  const Track track{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
  const PhaseIntegrals pi(train);
  const FastestRun run = fastest_run(pi, track);
  const OdeFastestRun ref = ode_fastest_run(train, track, 1e-13);
  ASSERT_EQ(run.signal_times_s.size(), 5u);
  ASSERT_EQ(run.signal_speeds_mps.size(), 5u);
  EXPECT_EQ(run.signal_times_s[0], 0.0);
  EXPECT_EQ(run.signal_speeds_mps[0], 0.0);
  EXPECT_EQ(run.signal_speeds_mps[4], 0.0);
  for (int j = 1; j < 5; ++j) {
    SCOPED_TRACE(j);
    EXPECT_CLOSE(run.signal_times_s[j], ref.times[j], 1e-8);
    EXPECT_CLOSE(run.signal_speeds_mps[j], ref.speeds[j], 1e-8);
    EXPECT_GT(run.signal_times_s[j], run.signal_times_s[j - 1]);
  }
  EXPECT_CLOSE(run.switch_position_m, ref.switch_position, 1e-8);
  EXPECT_CLOSE(run.switch_speed_mps, ref.switch_speed, 1e-10);
  EXPECT_EQ(run.journey_time_s(), run.signal_times_s[4]);
  // The seed's timetable is feasible for the leader: t(x_j) <= s_j.
  const std::vector<double> s = {0.0, 1200.0, 3600.0, 6000.0, 7200.0};
  for (int j = 1; j < 5; ++j) EXPECT_LT(run.signal_times_s[j], s[j]);
  // Consistency with the phase integrals: braking from the switch speed covers the rest.
  EXPECT_CLOSE(run.switch_position_m + pi.brake(run.switch_speed_mps, 0.0).distance_m, 144000.0,
               1e-14);
}

TEST(FastestRun, ShortTracksMatchOdeint) {
  // Short enough that the switch speed is well below the top speed.
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const Track track{{0.0, 300.0, 900.0, 1500.0, 2000.0}};
    const PhaseIntegrals pi(train);
    const FastestRun run = fastest_run(pi, track);
    const OdeFastestRun ref = ode_fastest_run(train, track, 1e-13);
    EXPECT_LT(run.switch_speed_mps, pi.top_speed_mps());
    EXPECT_CLOSE(run.switch_position_m, ref.switch_position, 1e-8);
    for (int j = 1; j < 5; ++j) {
      SCOPED_TRACE(j);
      EXPECT_CLOSE(run.signal_times_s[j], ref.times[j], 1e-8);
    }
  }
}

TEST(FastestRun, AllTrainsOnSeedTrackMatchOdeint) {
  const Track track{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const FastestRun run = fastest_run(PhaseIntegrals(train), track);
    const OdeFastestRun ref = ode_fastest_run(train, track, 1e-13);
    for (int j = 1; j < 5; ++j) {
      SCOPED_TRACE(j);
      EXPECT_CLOSE(run.signal_times_s[j], ref.times[j], 1e-8);
    }
  }
}

TEST(FastestRun, VeryLongTrackCruisesAtTopSpeed) {
  // 2000 km: the power curve reaches the top speed to within an ulp long before braking.
  const Train train;
  const PhaseIntegrals pi(train);
  const double vt = pi.top_speed_mps();
  const FastestRun run = fastest_run(pi, Track{{0.0, 1e6, 2e6}});
  EXPECT_LT(run.switch_speed_mps, vt);
  EXPECT_CLOSE(run.switch_speed_mps, vt, 1e-14);
  // Far from both ends the run is at the top speed: t(1000 km) = 1e6 / v_top + the time lost
  // accelerating, and the whole run is symmetric in that sense.
  const double lost_accelerating = run.signal_times_s[1] - 1e6 / vt;
  EXPECT_GT(lost_accelerating, 0.0);
  EXPECT_LT(lost_accelerating, 1000.0);
  EXPECT_CLOSE(run.signal_times_s[2] - run.signal_times_s[1],
               1e6 / vt + (pi.brake(run.switch_speed_mps, 0.0).time_s -
                           pi.brake(run.switch_speed_mps, 0.0).distance_m / vt),
               1e-12);
}

TEST(FastestRun, SingleSectionIsPowerThenBrake) {
  const Train train;
  const PhaseIntegrals pi(train);
  const FastestRun run = fastest_run(pi, Track{{0.0, 5000.0}});
  ASSERT_EQ(run.signal_times_s.size(), 2u);
  const double u = run.switch_speed_mps;
  EXPECT_CLOSE(pi.power(0.0, u).distance_m + pi.brake(u, 0.0).distance_m, 5000.0, 1e-13);
  EXPECT_CLOSE(run.journey_time_s(), pi.power(0.0, u).time_s + pi.brake(u, 0.0).time_s, 1e-13);
}

TEST(FastestRun, InvalidTrackGivesNaN) {
  const PhaseIntegrals pi{Train{}};
  const FastestRun run = fastest_run(pi, Track{{0.0, 100.0, 50.0}});
  ASSERT_EQ(run.signal_times_s.size(), 3u);
  EXPECT_TRUE(std::isnan(run.signal_times_s[1]));
  EXPECT_TRUE(std::isnan(run.switch_speed_mps));
}


// ---------------------------------------------------------------------------------------------
// FastestRun on graded and limited lines, with a force limit and a maximum speed.

// An odeint integration in time of the run's own controls (traction p = min(P, F v), hold,
// full brake), the gradient and cap taken from the track at the train's position, carried
// through the whole run from rest without restarting at the arcs. It checks the arcs' integrals
// and switch points: every arc must end where and at the speed the run says, the last brake
// must stop the train at x_n, and the speed must never exceed the cap.
struct OdeCheck {
  std::vector<double> signal_times, signal_speeds;
  std::vector<double> arc_end_speeds;
  double stop_position = kNaN;
  double max_cap_excess = 0.0;  // max (v - cap(x)), m/s
};

OdeCheck ode_check(const Train& train, const Track& track, const FastestRun& run) {
  namespace ode = boost::numeric::odeint;
  OdeCheck out;
  const auto& xs = track.signals_m;
  out.signal_times.assign(xs.size(), kNaN);
  out.signal_speeds.assign(xs.size(), kNaN);
  out.signal_times[0] = 0.0;
  out.signal_speeds[0] = 0.0;
  auto cap = [&](double x) { return std::min(track.speed_limit_mps_at(x), train.max_speed_mps); };
  // Start a hair after rest: v ~ F t with a force limit, v ~ sqrt(2 P t) without.
  double t = 1e-9;
  const double a0 = train.gradient_accel_mps2(track.permille_at(0.0));
  State s = std::isfinite(train.force_limit_mps2)
                ? State{0.0, (train.force_limit_mps2 - train.r0_mps2 + a0) * t}
                : State{0.0, std::sqrt(2.0 * train.power_w_per_kg * t)};
  std::size_t next_signal = 1;
  for (std::size_t k = 0; k < run.arcs.size(); ++k) {
    const FastestArc& arc = run.arcs[k];
    const bool last = k + 1 == run.arcs.size();
    const double hold_v = arc.v_start_mps;
    if (arc.kind == FastestArcKind::kHold) {
      // A hold is exact: constant speed.
      s[1] = hold_v;
      const double t0 = t, x0 = s[0];
      while (next_signal < xs.size() && xs[next_signal] <= arc.x_end_m) {
        out.signal_times[next_signal] = t0 + (xs[next_signal] - x0) / hold_v;
        out.signal_speeds[next_signal] = hold_v;
        ++next_signal;
      }
      t += (arc.x_end_m - x0) / hold_v;
      s[0] = arc.x_end_m;
      out.arc_end_speeds.push_back(hold_v);
      out.max_cap_excess = std::max(out.max_cap_excess, hold_v - cap(x0));
      continue;
    }
    // The gradient of the arc's stretch of track (steps may overshoot the arc's end).
    const double a =
        train.gradient_accel_mps2(track.permille_at(0.5 * (arc.x_start_m + arc.x_end_m)));
    auto rhs = [&](const State& y, State& d, double) {
      const double v = std::max(y[1], 1e-300);
      const double r = train.resistance(v);
      d[0] = v;
      if (arc.kind == FastestArcKind::kTraction)
        d[1] = std::min(train.power_w_per_kg / v, train.force_limit_mps2) - r + a;
      else
        d[1] = -train.brake_mps2 - r + a;
    };
    auto stepper = ode::make_dense_output(1e-13, 1e-13, ode::runge_kutta_dopri5<State>());
    stepper.initialize(s, t, 1e-3);
    auto done = [&](const State& y) { return last ? y[1] <= 0.0 : y[0] >= arc.x_end_m; };
    int guard = 0;
    while (!done(stepper.current_state()) && ++guard < 10000000) {
      stepper.do_step(rhs);
      const State& y = stepper.current_state();
      // (A step past the arc's end runs the arc's control too far; its end is checked below.)
      if (y[0] <= arc.x_end_m) out.max_cap_excess = std::max(out.max_cap_excess, y[1] - cap(y[0]));
      while (next_signal + 1 < xs.size() && xs[next_signal] <= std::min(y[0], arc.x_end_m)) {
        const auto [ts, vs] = PowerOde::locate(stepper, xs[next_signal]);
        out.signal_times[next_signal] = ts;
        out.signal_speeds[next_signal] = vs;
        ++next_signal;
      }
    }
    if (last) {
      // Where the speed reaches zero, by bisection on the dense output.
      double lo = stepper.previous_time(), hi = stepper.current_time();
      State y;
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        stepper.calc_state(mid, y);
        (y[1] > 0.0 ? lo : hi) = mid;
      }
      stepper.calc_state(hi, y);
      out.stop_position = y[0];
      out.signal_times.back() = hi;
      out.signal_speeds.back() = 0.0;
      out.arc_end_speeds.push_back(0.0);
    } else {
      const auto [te, ve] = PowerOde::locate(stepper, arc.x_end_m);
      stepper.calc_state(te, s);
      t = te;
      s[0] = arc.x_end_m;
      out.arc_end_speeds.push_back(ve);
    }
  }
  return out;
}

Train real_train() {
  Train t = make_train(8.0, 0.8, 1.2e-2, 2.5e-4, 5e-5);  // ~ a regional EMU, per kg
  t.force_limit_mps2 = 0.9;
  t.max_speed_mps = 160.0 / 3.6;
  t.rotating_mass_factor = 0.06;
  return t;
}

// 24 km with gentle and steep grades both ways and limits that bind: a drop reached on a steep
// uphill (the run slows under traction into it), a downhill held at a limit with the brake.
Track real_track() {
  Track track;
  track.signals_m = {0.0, 1800.0, 3500.0, 5200.0, 7000.0, 9100.0, 11000.0, 12600.0, 14500.0,
                     16300.0, 18000.0, 20100.0, 22000.0, 24000.0};
  track.gradients = {{0.0, 0.0},     {1200.0, 4.0},  {3000.0, -6.0}, {6500.0, 12.0},
                     {9000.0, -2.5}, {11500.0, 22.0}, {13800.0, -14.0}, {16000.0, 1.5},
                     {19500.0, -8.0}, {21000.0, 3.0}};
  track.speed_limits = {{0.0, 120.0 / 3.6},     {4000.0, 80.0 / 3.6},  {5500.0, 140.0 / 3.6},
                        {13000.0, 60.0 / 3.6},  {14200.0, 100.0 / 3.6}, {17500.0, 70.0 / 3.6},
                        {18200.0, 160.0 / 3.6}, {22500.0, 90.0 / 3.6}};
  return track;
}

void expect_matches_ode(const Train& train, const Track& track, double time_tol_s) {
  const FastestRun run = fastest_run(PhaseIntegrals(train), track);
  ASSERT_TRUE(run.ok()) << run.message;
  const OdeCheck ref = ode_check(train, track, run);
  ASSERT_EQ(ref.arc_end_speeds.size(), run.arcs.size());
  for (std::size_t k = 0; k < run.arcs.size(); ++k) {
    SCOPED_TRACE("arc " + std::to_string(k) + " " + to_string(run.arcs[k].kind));
    EXPECT_CLOSE(ref.arc_end_speeds[k], run.arcs[k].v_end_mps, 1e-8, 1e-7);
    if (k > 0) {
      EXPECT_EQ(run.arcs[k].x_start_m, run.arcs[k - 1].x_end_m);
      EXPECT_EQ(run.arcs[k].t_start_s, run.arcs[k - 1].t_end_s);
      EXPECT_EQ(run.arcs[k].v_start_mps, run.arcs[k - 1].v_end_mps);
    }
  }
  EXPECT_CLOSE(ref.stop_position, track.signals_m.back(), 0.0, 1e-5);
  EXPECT_LT(ref.max_cap_excess, 1e-7);
  for (std::size_t j = 1; j < track.signals_m.size(); ++j) {
    SCOPED_TRACE("signal " + std::to_string(j));
    EXPECT_CLOSE(run.signal_times_s[j], ref.signal_times[j], 0.0, time_tol_s);
    EXPECT_CLOSE(run.signal_speeds_mps[j], ref.signal_speeds[j], 1e-8, 1e-7);
    EXPECT_GT(run.signal_times_s[j], run.signal_times_s[j - 1]);
  }
}

TEST(FastestRunGraded, GradedLimitedForceLimitedLineMatchesOdeint) {
  expect_matches_ode(real_train(), real_track(), 1e-8);
}

TEST(FastestRunGraded, EveryTrainOnGradedLimitedLineMatchesOdeint) {
  for (const auto& [name, base] : trains()) {
    SCOPED_TRACE(name);
    Train train = base;
    train.force_limit_mps2 = 0.6 * train.brake_mps2 + 0.3;
    Track track = real_track();
    // Grades each train can climb and brake on: within its traction at the lowest limit and
    // its brake.
    for (auto& g : track.gradients) g.permille = std::clamp(g.permille, -10.0, 8.0);
    const FastestRun run = fastest_run(PhaseIntegrals(train), track);
    ASSERT_TRUE(run.ok()) << run.message;
    expect_matches_ode(train, track, 1e-8);
  }
}

TEST(FastestRunGraded, ForceLimitOnLevelTrackMatchesOdeint) {
  Train train = make_train(3.0, 0.3, 6.75e-3, 0.0, 5e-5);
  train.force_limit_mps2 = 0.2;  // binds below P / F = 15 m/s
  expect_matches_ode(train, Track{{0.0, 2000.0, 7000.0, 20000.0}}, 1e-8);
}

// A climb so steep that the equilibrium speed of full traction is below P/F: there the pole's
// branch is the force-limited one (its own closed forms).
TEST(FastestRunGraded, EquilibriumOnTheForceLimitedBranchMatchesOdeint) {
  Train train = real_train();
  train.force_limit_mps2 = 0.3;
  Track track{{0.0, 2500.0, 6000.0, 9000.0, 14000.0, 16000.0}};
  track.gradients = {{0.0, 0.0}, {3000.0, 28.0}, {13000.0, -5.0}};
  track.speed_limits = {{0.0, 35.0}, {14500.0, 20.0}};
  const FastestRun run = fastest_run(PhaseIntegrals(train), track);
  ASSERT_TRUE(run.ok()) << run.message;
  // The climb ends below P/F, still slowing towards V_e: r(V_e) = F + a.
  const double e = train.force_limit_mps2 + train.gradient_accel_mps2(28.0) - train.r0_mps2;
  const double v_e = (-train.r1_per_s + std::sqrt(train.r1_per_s * train.r1_per_s +
                                                  4.0 * train.r2_per_m * e)) /
                     (2.0 * train.r2_per_m);
  const double pf = train.power_w_per_kg / train.force_limit_mps2;
  double v_climb_end = 0.0;
  for (const FastestArc& arc : run.arcs)
    if (arc.x_end_m == 13000.0) v_climb_end = arc.v_end_mps;
  EXPECT_LT(v_climb_end, pf - 1.0);
  EXPECT_GT(v_climb_end, v_e);
  expect_matches_ode(train, track, 1e-8);
}

TEST(FastestRunGraded, NeverExceedsTheCap) {
  const Train train = real_train();
  const Track track = real_track();
  const FastestRun run = fastest_run(PhaseIntegrals(train), track);
  ASSERT_TRUE(run.ok()) << run.message;
  for (const FastestArc& arc : run.arcs) {
    // Both ends of every arc and the signal speeds stay under the cap, on both sides of a change
    // (an arc lies on one piece, so its end at a drop is under the lower limit).
    const double lo_cap = std::min(track.speed_limit_mps_at(arc.x_start_m),
                                   track.speed_limit_mps_at(std::nextafter(arc.x_end_m, 0.0)));
    EXPECT_LE(arc.v_start_mps, std::min(lo_cap, train.max_speed_mps) * (1 + 1e-15));
    EXPECT_LE(arc.v_end_mps, std::min(track.speed_limit_mps_at(arc.x_end_m), lo_cap) * (1 + 1e-15))
        << "at x = " << arc.x_end_m;
    if (arc.kind == FastestArcKind::kHold) {
      EXPECT_EQ(arc.v_start_mps, std::min(track.speed_limit_mps_at(arc.x_start_m),
                                          train.max_speed_mps));
    }
  }
  // Every binding limit is held somewhere, and the steep uphill at 11.5 km slows the run.
  int holds = 0;
  bool slowed = false;
  for (const FastestArc& arc : run.arcs) {
    holds += arc.kind == FastestArcKind::kHold;
    slowed = slowed || (arc.kind == FastestArcKind::kTraction && arc.v_end_mps < arc.v_start_mps);
  }
  EXPECT_GE(holds, 4);
  EXPECT_TRUE(slowed);
}

// A constant gradient is level track with r0 shifted by -a (per unit effective mass): the general
// path against the seed's closed forms on the shifted train.
TEST(FastestRunGraded, ConstantGradientIsLevelTrackWithShiftedR0) {
  for (const double permille : {3.0, 0.5, -0.6, 10.0}) {
    for (const auto& [name, base] : trains()) {
      SCOPED_TRACE(std::string(name) + " at " + std::to_string(permille) + " per mille");
      Train graded = base;
      graded.rotating_mass_factor = 0.08;
      const double a = graded.gradient_accel_mps2(permille);
      if (base.r0_mps2 - a < 0.0) continue;  // the shifted train must be a valid level train
      Train shifted = base;
      shifted.r0_mps2 = base.r0_mps2 - a;
      shifted.brake_mps2 = base.brake_mps2;
      Track level{{0.0, 1500.0, 6000.0, 15000.0, 16500.0}};
      Track track = level;
      track.gradients = {{0.0, permille}};
      const FastestRun run = fastest_run(PhaseIntegrals(graded), track);
      const FastestRun ref = fastest_run(PhaseIntegrals(shifted), level);
      ASSERT_TRUE(run.ok()) << run.message;
      ASSERT_TRUE(fastest_run_is_seed_case(shifted, level));
      for (std::size_t j = 1; j < level.signals_m.size(); ++j) {
        SCOPED_TRACE(j);
        EXPECT_CLOSE(run.signal_times_s[j], ref.signal_times_s[j], 1e-11);
        EXPECT_CLOSE(run.signal_speeds_mps[j], ref.signal_speeds_mps[j], 1e-9, 1e-12);
      }
      EXPECT_CLOSE(run.switch_position_m, ref.switch_position_m, 1e-11);
    }
  }
}

// A limit above everything the train reaches takes the general path and must give the seed's
// numbers; level track with no limit takes the seed's path, bit for bit as before.
TEST(FastestRunGraded, UnbindingLimitAndLevelTrackGiveTheSeedsNumbers) {
  for (const auto& [name, train] : trains()) {
    SCOPED_TRACE(name);
    const Track level{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}};
    Track limited = level;
    limited.speed_limits = {{0.0, 2.0 * train.top_speed_mps()}, {50000.0, 3.0 * train.top_speed_mps()}};
    const FastestRun seed = fastest_run(PhaseIntegrals(train), level);
    const FastestRun general = fastest_run(PhaseIntegrals(train), limited);
    ASSERT_TRUE(general.ok()) << general.message;
    EXPECT_TRUE(fastest_run_is_seed_case(train, level));
    EXPECT_FALSE(fastest_run_is_seed_case(train, limited));
    for (std::size_t j = 1; j < level.signals_m.size(); ++j) {
      SCOPED_TRACE(j);
      EXPECT_CLOSE(general.signal_times_s[j], seed.signal_times_s[j], 1e-11);
    }
  }
  // The seed's journey, exactly as before issue 14.
  const FastestRun seed = fastest_run(PhaseIntegrals(Train{}), Track{{0.0, 20000.0, 84000.0, 132000.0, 144000.0}});
  EXPECT_EQ(seed.arcs.size(), 2u);
  EXPECT_EQ(seed.status, FastestRunStatus::kOk);
}

TEST(FastestRunGraded, InfeasibleLinesSayWhy) {
  Train weak = make_train(0.3, 0.3, 1e-2, 2e-4, 2e-5);
  weak.force_limit_mps2 = 0.1;
  Track steep{{0.0, 5000.0, 10000.0}};
  steep.gradients = {{0.0, 0.0}, {2000.0, 12.0}};  // a = -0.118 > F - r: it stalls
  FastestRun run = fastest_run(PhaseIntegrals(weak), steep);
  EXPECT_EQ(run.status, FastestRunStatus::kInfeasible);
  EXPECT_CONTAINS(run.message, "stalls");
  EXPECT_TRUE(std::isnan(run.journey_time_s()));

  steep.gradients = {{0.0, 12.0}};  // cannot even start
  run = fastest_run(PhaseIntegrals(weak), steep);
  EXPECT_EQ(run.status, FastestRunStatus::kInfeasible);
  EXPECT_CONTAINS(run.message, "cannot start");

  steep.gradients = {{0.0, 0.0}, {2000.0, -40.0}};  // a = 0.39 > Q + r0
  run = fastest_run(PhaseIntegrals(weak), steep);
  EXPECT_EQ(run.status, FastestRunStatus::kInfeasible);
  EXPECT_CONTAINS(run.message, "brake");

  Train bad = weak;
  bad.force_limit_mps2 = -1.0;
  run = fastest_run(PhaseIntegrals(bad), steep);
  EXPECT_EQ(run.status, FastestRunStatus::kInvalidInput);
  EXPECT_CONTAINS(run.message, "max_force");
}

}  // namespace
}  // namespace ttsep

namespace {

// Near the top speed P - phi(v) ~ phi'(v_top) (v_top - v), so the distance between the speeds
// v_top - 2g and v_top - g tends to A ln 2 with A = v_top^2 / phi'(v_top), and the time to
// v_top ln 2 / phi'(v_top): an asymptotic value independent of the closed form. With the gaps
// passed exactly this holds down to g = 1e-10 v_top, where a v rounded to a double carries an
// error of 1e-5 g; without them the log term would be off by that much.
TEST(PhaseIntegrals, PowerWithExactGapsResolvesTheTopSpeed) {
  const ttsep::Train train{3.0, 0.3, 6.75e-3, 1e-4, 5e-5};
  const ttsep::PhaseIntegrals integrals(train);
  const double vt = integrals.top_speed_mps();
  const double slope = train.phi_slope(vt);
  for (double rel : {1e-6, 1e-8, 1e-10}) {
    const double g = rel * vt;
    const auto near = integrals.power(10.0, vt - g, -1.0, g);
    const auto nearer = integrals.power(10.0, vt - 2.0 * g, -1.0, 2.0 * g);
    const double dx = near.distance_m - nearer.distance_m;
    const double dt = near.time_s - nearer.time_s;
    // The O(g) correction of the asymptote is below rel * 1e3 here.
    EXPECT_CLOSE(dx, vt * vt / slope * std::log(2.0), 1e-9 + 1e3 * rel) << rel;
    EXPECT_CLOSE(dt, vt / slope * std::log(2.0), 1e-9 + 1e3 * rel) << rel;
  }
}

}  // namespace
