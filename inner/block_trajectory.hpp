#pragma once
// Internal to the inner solver: the trajectory of one block (its arcs and holds, with their
// distance, time and energy) and the builder that the shapes of block_shapes.hpp draw it
// with. Distance, time and the costate line carry their derivatives by the block's local
// unknowns (a Jet, forward-mode): the derivative of a phase integral by an end speed is its
// integrand there (the closed forms are integrals of it), so they are exact and cheap.

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>
#include <limits>

#include "inner/phase_integrals.hpp"
#include "inner/solver_tolerances.hpp"
#include "inner/strategy.hpp"

namespace ttsep::detail {

// Local unknowns of block b, the Jet's derivative slots: its w and sigma, the speed at its
// start (u of block b - 1, as xi) and the speed at its end (u of block b).
enum JetSlot { kJetW = 0, kJetSigma = 1, kJetUIn = 2, kJetUOut = 3 };
constexpr int kJetSlots = 4;
using Jet = Eigen::AutoDiffScalar<Eigen::Matrix<double, kJetSlots, 1>>;
inline Jet constant(double v) { return Jet(v, Jet::DerType::Zero()); }
inline Jet variable(double v, JetSlot slot, double d_by_slot) {
  Jet j(v, Jet::DerType::Zero());
  j.derivatives()[slot] = d_by_slot;
  return j;
}

constexpr double kUnknownGap = std::numeric_limits<double>::quiet_NaN();

// Reference slope and intercept that scale a pure block's line unknowns to order one.
struct LineScale {
  double lambda_ref, mu_ref;
  LineScale(const Train& t, double v_top)
      : lambda_ref(t.phi_slope(0.5 * v_top)), mu_ref(t.psi(0.5 * v_top)) {}
};

struct BlockSpec {
  double length_m = 0.0;
  double time_s = 0.0;  // time allowed: t(end signal) - t(start signal)
  bool first = false;
  bool final = false;
};

// One arc or hold of a block's trajectory.
struct Piece {
  PhaseKind kind;
  double v0_mps, v1_mps;  // start and end speed (equal for a hold)
  ArcIntegrals integrals;
  // ln of the true gaps to the top speed at the ends of a power arc or hold, where known
  double log_gap0 = kUnknownGap, log_gap1 = kUnknownGap;
};

// (A new field needs its default in TrajectoryBuilder::reset too.)
struct BlockTrajectory {
  Jet lambda = constant(0.0), mu = constant(0.0);
  PhaseKind entry = PhaseKind::kPower;  // arc type at the block start (kPower or kCoast)
  PhaseKind exit = PhaseKind::kCoast;   // arc type at the block end
  double hold_length_m = 0.0;
  double brake_speed_mps = 0.0;
  Piece pieces[4];
  int n_pieces = 0;
  Jet distance_m = constant(0.0), time_s = constant(0.0);
  double energy = 0.0;
  bool finite = true;  // false when a speed left (0, top speed) and integrals are meaningless
};

// The inputs of one block's trajectory and the operations its shapes draw it with, into
// `out` (reset to an empty trajectory here): drawn in place, a residual's trajectories are
// not copied twice more on their way into its vector.
class TrajectoryBuilder {
 public:
  TrajectoryBuilder(const PhaseIntegrals& integrals, const BlockSpec& spec,
                    const LineScale& scale, const SolverTolerances& tol, bool brake_exits,
                    BlockTrajectory& out)
      : integrals(integrals), train(integrals.train()), spec(spec), scale(scale), tol(tol),
        brake_exits(brake_exits), v_top(integrals.top_speed_mps()), t(out) {
    reset(t);
  }
  // `t` as BlockTrajectory{} leaves it, field by field: assigning a BlockTrajectory{} built
  // on the stack stalls its copy on store-to-load forwarding (a few per cent of a warm solve).
  static void reset(BlockTrajectory& t) {
    t.lambda = constant(0.0);
    t.mu = constant(0.0);
    t.entry = PhaseKind::kPower;
    t.exit = PhaseKind::kCoast;
    t.hold_length_m = 0.0;
    t.brake_speed_mps = 0.0;
    for (Piece& p : t.pieces) {
      p.kind = PhaseKind::kPower;
      p.v0_mps = 0.0;
      p.v1_mps = 0.0;
      p.integrals.distance_m = 0.0;
      p.integrals.time_s = 0.0;
      p.integrals.energy = 0.0;
      p.log_gap0 = kUnknownGap;
      p.log_gap1 = kUnknownGap;
    }
    t.n_pieces = 0;
    t.distance_m = constant(0.0);
    t.time_s = constant(0.0);
    t.energy = 0.0;
    t.finite = true;
  }

  const PhaseIntegrals& integrals;
  const Train& train;
  const BlockSpec& spec;
  const LineScale& scale;
  const SolverTolerances& tol;
  const bool brake_exits;
  const double v_top;

  // Set by the block model before a shape draws: the unknowns (z_w as a speed where the
  // shape says so), the end speeds, and ln of their true gaps to the top speed where known.
  double z_w = 0.0, z_sigma = 0.0;
  Jet w = constant(0.0), sigma = constant(0.0), u_in = constant(0.0), u_out = constant(0.0);
  double w_gap = kUnknownGap, in_gap = kUnknownGap, out_gap = kUnknownGap;
  bool has_prev = false;  // a block before this one (u_in is an unknown)
  BlockTrajectory& t;

  void fail() { t.finite = false; }
  // Line functions of a speed, with their derivatives.
  Jet phi(const Jet& v) const;
  Jet phi_slope(const Jet& v) const;
  Jet psi(const Jet& v) const;

  void add_power(const Jet& v0, const Jet& v1, double gap0, double gap1);
  void add_coast(const Jet& v0, const Jet& v1) { add_falling(PhaseKind::kCoast, v0, v1); }
  void add_brake(const Jet& v0, const Jet& v1) { add_falling(PhaseKind::kBrake, v0, v1); }
  // kPower or kCoast, as the shape's direction says.
  void add_arc(PhaseKind kind, const Jet& v0, const Jet& v1, double gap0 = kUnknownGap,
               double gap1 = kUnknownGap);
  void add_hold(const Jet& v, const Jet& length_m, double gap);
  void add_wait(const Jet& time_s);
  // The final block coasts to where the line crosses zero, then brakes to rest.
  void add_coast_brake(const Jet& from);
  // The exit arc of a block that is not final. A coast that would fall below the speed where
  // the line crosses zero (mu / lambda) brakes from there into the end signal instead (with
  // brake_exits): a latest time so early that the train must brake before it.
  void add_exit(PhaseKind kind, const Jet& from, double gap_from);

 private:
  void add_falling(PhaseKind kind, const Jet& v0, const Jet& v1);  // coast or brake
  void add(PhaseKind kind, double v0, double v1, const ArcIntegrals& a, const Jet& distance,
           const Jet& time);
};

inline PhaseKind direction(double from_mps, double to_mps) {
  return to_mps >= from_mps ? PhaseKind::kPower : PhaseKind::kCoast;
}

}  // namespace ttsep::detail
