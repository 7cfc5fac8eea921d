#pragma once
// Internal helpers of PhaseIntegrals (and fastest_run): closed forms of integrals of rational
// functions with a quadratic denominator, written so that every term keeps its relative
// accuracy on short intervals and near degenerate coefficients.
//
//   q(v) = a v^2 + b v + c,  a, b, c >= 0, q > 0 for v > 0.
//
// Two closed forms of  I = int_{v0}^{v1} (B v + C) / q(v) dv  are used:
//  - "log/atan": I = B/(2a) ln(q1/q0) + (C - B b/(2a)) J0,  J0 = int 1/q, chosen when the roots
//    are complex or close together (disc < b^2/4); there b/(2a) is at most twice the smallest
//    root modulus, so the two terms cancel by at most ~(1 + 2 R/v).
//  - partial fractions: I = alpha ln((v1-rho+)/(v0-rho+)) + beta/m ln((1+m v1)/(1+m v0)), with
//    rho+ the root nearest 0 and m = -1/rho- >= 0 (m = 0 when a = 0, q linear), chosen when the
//    roots are well separated (disc >= b^2/4), including the linear case a = 0.
// Differences are never formed as F(v1) - F(v0): logarithms of ratios use log1p of the exact
// increment, the arctangent difference uses the addition formula, and both are written as
// h * (smooth function) so that h -> 0 and disc -> 0 are continuous.
// Below R/8 (R = smallest root modulus) the closed forms lose digits to cancellation of terms
// that are individually much larger than the integrand, so a Taylor series is used there.

#include <array>
#include <cmath>
#include <limits>

namespace ttsep::detail {

// log1p(z)/z and atan(z)/z, continuous at 0 (log1p and atan are accurate for tiny z, so only
// exact 0 needs care).
inline double log1p_over(double z) { return z == 0.0 ? 1.0 : std::log1p(z) / z; }
inline double atan_over(double z) { return z == 0.0 ? 1.0 : std::atan(z) / z; }

// P - phi(v) = (v_top - v) q(v) with phi(v) = r0 v + r1 v^2 + r2 v^3 and phi(v_top) = P:
// q(v) = r2 v^2 + (r1 + r2 v_top) v + r(v_top), every term >= 0 (no cancellation).
struct PowerFactor {
  double c2 = 0.0, c1 = 0.0, c0 = 0.0;
  static PowerFactor make(double r0, double r1, double r2, double v_top) {
    PowerFactor f;
    f.c2 = r2;
    f.c1 = r1 + r2 * v_top;
    f.c0 = r0 + v_top * f.c1;
    return f;
  }
};

struct Quadratic {
  double a = 0.0, b = 0.0, c = 0.0;
  double disc = 0.0;       // b^2 - 4ac
  double s = 0.0;          // sqrt(|disc|)
  bool partial = false;    // partial-fraction form (well separated real roots, or a == 0)
  double rho_plus = 0.0;   // real root nearest 0 (<= 0), partial form only
  double m = 0.0;          // -1/rho_minus >= 0, partial form only
  double radius = 0.0;     // smallest modulus of a root (0 when c == 0)

  static Quadratic make(double a, double b, double c) {
    Quadratic q;
    q.a = a;
    q.b = b;
    q.c = c;
    q.disc = std::fma(b, b, -4.0 * a * c);
    q.s = std::sqrt(std::abs(q.disc));
    q.partial = q.disc > 0.0 && 4.0 * q.disc >= b * b;
    if (q.partial) {
      q.rho_plus = -2.0 * c / (b + q.s);
      q.m = 2.0 * a / (b + q.s);
    }
    if (c == 0.0) {
      q.radius = 0.0;
    } else if (q.disc < 0.0) {
      q.radius = std::sqrt(c / a);
    } else {
      q.radius = 2.0 * c / (b + q.s);
    }
    return q;
  }

  double operator()(double v) const { return c + v * (b + a * v); }

  // int_{v0}^{v1} dv / q(v): a single term in every case, so no cancellation.
  // Diverges (+-inf) when q(v0) == 0, i.e. v0 = 0 with c = 0.
  double reciprocal_integral(double v0, double v1) const {
    const double h = v1 - v0;
    if ((*this)(v0) == 0.0 && h != 0.0) return h * std::numeric_limits<double>::infinity();
    if (disc < 0.0) {
      // (2/s) [atan(w1/s) - atan(w0/s)], w = 2 a v + b, by the addition formula.
      const double den = 2.0 * c + b * (v0 + v1) + 2.0 * a * v0 * v1;  // (w0 w1 + s^2)/(2a)
      if (den > 0.0) {
        const double x = h / den;
        return 2.0 * x * atan_over(s * x);
      }
      return 2.0 / s * (std::atan((2.0 * a * v1 + b) / s) - std::atan((2.0 * a * v0 + b) / s));
    }
    // (1/s) ln[(w1 - s)(w0 + s) / ((w1 + s)(w0 - s))] with w0 - s = 4 a q(v0) / (w0 + s).
    const double w0 = 2.0 * a * v0 + b;
    const double w1 = 2.0 * a * v1 + b;
    const double y = h * (w0 + s) / ((w1 + s) * (*this)(v0));
    const double z = s * y;  // z/s == y to one rounding, so log1p(z)/s keeps y's accuracy
    if (z == 0.0 || std::isinf(y)) return y;
    return std::log1p(z) / s;
  }

  // The two basis integrals of the chosen form (log/atan: ln(q1/q0), J0; partial fractions:
  // ln((v1-rho+)/(v0-rho+)), (1/m) ln((1+m v1)/(1+m v0))).
  struct Basis {
    double first = 0.0;
    double second = 0.0;
  };
  Basis basis(double v0, double v1) const {
    const double h = v1 - v0;
    Basis r;
    if (!partial) {
      r.first = std::log1p(h * (a * (v0 + v1) + b) / (*this)(v0));
      r.second = reciprocal_integral(v0, v1);
    } else {
      r.first = std::log1p(h / (v0 - rho_plus));
      const double u = 1.0 + m * v0;
      r.second = h / u * log1p_over(m * h / u);
    }
    return r;
  }
};

// The coefficients of  (B v + C)/q  in both closed forms.
struct LinearOverQuadratic {
  double ln_coef = 0.0, atan_coef = 0.0;  // log/atan form
  double alpha = 0.0, beta = 0.0;         // partial fractions: alpha/(v-rho+) + beta/(1+m v)

  static LinearOverQuadratic make(const Quadratic& q, double B, double C) {
    LinearOverQuadratic n;
    if (!q.partial) {
      n.ln_coef = B / (2.0 * q.a);
      n.atan_coef = C - B * q.b / (2.0 * q.a);
    } else {
      n.alpha = (B * q.rho_plus + C) / q.s;
      n.beta = (B - C * q.m) / q.s;
    }
    return n;
  }

  double combine(const Quadratic& q, const Quadratic::Basis& basis) const {
    if (!q.partial) {
      return ln_coef * basis.first + (atan_coef == 0.0 ? 0.0 : atan_coef * basis.second);
    }
    return (alpha == 0.0 ? 0.0 : alpha * basis.first) + beta * basis.second;
  }
};

// A truncated power series  f(v) = sum_j d_j * j v^(j-1), integrated exactly:
// int_{v0}^{v1} f = sum_j d_j (v1^j - v0^j) = h sum_j d_j E_j with E_j = (v1^j - v0^j)/h,
// E_1 = 1, E_j = v1 E_{j-1} + v0^(j-1): all terms positive for 0 <= v0 <= v1, so short
// intervals keep full relative accuracy.
inline constexpr int kSeriesTerms = 20;  // radius ratio 1/8: truncation 8^-20 ~ 1e-18
inline constexpr int kMaxPower = kSeriesTerms + 2;

struct PowerSeries {
  std::array<double, kMaxPower + 1> d{};  // d[0] unused
  int highest = 0;                         // d_j == 0 for j > highest
  double limit = 0.0;                      // valid (and accurate) for |v| <= limit

  // Coefficients t_m of  f(v) = v^p sum_m t_m v^m, m = 0..kSeriesTerms-1.
  static PowerSeries make(const std::array<double, kSeriesTerms>& t, int p, double limit) {
    PowerSeries s;
    for (int mm = 0; mm < kSeriesTerms; ++mm) {
      const int j = mm + p + 1;
      s.d[j] = t[mm] / j;
    }
    s.highest = kSeriesTerms + p;
    s.limit = limit;
    return s;
  }

  double integrate(double v0, double v1) const {
    double e = 1.0, p = 1.0, sum = d[1];
    for (int j = 2; j <= highest; ++j) {
      p *= v0;
      e = v1 * e + p;
      sum += d[j] * e;
    }
    return (v1 - v0) * sum;
  }
};

// Two series over the same interval (shares the powers).
inline void integrate_pair(const PowerSeries& s1, const PowerSeries& s2, double v0, double v1,
                           double& out1, double& out2) {
  const int highest = s1.highest > s2.highest ? s1.highest : s2.highest;
  double e = 1.0, p = 1.0, sum1 = s1.d[1], sum2 = s2.d[1];
  for (int j = 2; j <= highest; ++j) {
    p *= v0;
    e = v1 * e + p;
    sum1 += s1.d[j] * e;
    sum2 += s2.d[j] * e;
  }
  const double h = v1 - v0;
  out1 = h * sum1;
  out2 = h * sum2;
}

// Taylor coefficients of (B v + C)/q(v) about 0 (needs c > 0): g q = B v + C.
inline std::array<double, kSeriesTerms> linear_over_quadratic_taylor(const Quadratic& q, double B,
                                                                      double C) {
  std::array<double, kSeriesTerms> g{};
  g[0] = C / q.c;
  g[1] = (B - q.b * g[0]) / q.c;
  for (int mm = 2; mm < kSeriesTerms; ++mm) g[mm] = -(q.b * g[mm - 1] + q.a * g[mm - 2]) / q.c;
  return g;
}

// Split [lo, hi] (lo <= hi) at +-limit: `series(x0, x1)` on the part inside, `closed(x0, x1)`
// on the parts outside.
template <class Series, class Closed>
void for_segments(double lo, double hi, double limit, const Series& series, const Closed& closed) {
  if (!(limit > 0.0)) {
    closed(lo, hi);
    return;
  }
  if (lo < -limit) closed(lo, hi < -limit ? hi : -limit);
  const double s_lo = lo > -limit ? lo : -limit;
  const double s_hi = hi < limit ? hi : limit;
  if (s_lo < s_hi) series(s_lo, s_hi);
  if (hi > limit) closed(lo > limit ? lo : limit, hi);
}

// int_{v0}^{v1} (B v + C)/q dv for a fixed q and numerator, robust over the whole range.
struct RationalIntegral {
  Quadratic q;
  LinearOverQuadratic num;
  PowerSeries series;  // limit 0 when there is none (c == 0)

  static RationalIntegral make(const Quadratic& q, double B, double C) {
    RationalIntegral r;
    r.q = q;
    r.num = LinearOverQuadratic::make(q, B, C);
    if (q.c > 0.0) {
      r.series = PowerSeries::make(linear_over_quadratic_taylor(q, B, C), 0, q.radius / 8.0);
    }
    return r;
  }

  double closed(double v0, double v1) const { return num.combine(q, q.basis(v0, v1)); }

  // Signed: swapping the limits negates exactly.
  double operator()(double v0, double v1) const {
    const bool swap = v1 < v0;
    const double lo = swap ? v1 : v0, hi = swap ? v0 : v1;
    if (std::isnan(lo) || std::isnan(hi)) return lo + hi;
    double r = 0.0;
    for_segments(
        lo, hi, series.limit, [&](double x0, double x1) { r += series.integrate(x0, x1); },
        [&](double x0, double x1) { r += closed(x0, x1); });
    return swap ? -r : r;
  }

  // (*this)(v0, v1) and the signed int_{v0}^{v1} dv/q together (a coast's or brake's distance
  // and time). Where the whole interval takes the log/atan form, its basis already holds the
  // reciprocal integral: computed once, with the same bits as the two computed apart.
  void with_reciprocal(double v0, double v1, double& integral, double& reciprocal) const {
    const bool swap = v1 < v0;
    const double lo = swap ? v1 : v0, hi = swap ? v0 : v1;
    if (!q.partial && (!(series.limit > 0.0) || lo > series.limit) && !std::isnan(lo) &&
        !std::isnan(hi)) {
      const Quadratic::Basis basis = q.basis(lo, hi);
      const double r = 0.0 + num.combine(q, basis);  // as operator()'s sum from 0
      integral = swap ? -r : r;
      reciprocal = swap ? -basis.second : basis.second;
      return;
    }
    integral = (*this)(v0, v1);
    reciprocal = swap ? -q.reciprocal_integral(v1, v0) : q.reciprocal_integral(v0, v1);
  }
};

}  // namespace ttsep::detail
