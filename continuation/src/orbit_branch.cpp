// The branch of periodic orbits (orbit_branch.hpp): the problem G(s, p) = P(s; p) - s on the
// period map, and each point's description by the orbit solver.
#include "coulomb2d/continuation/orbit_branch.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>

#include "coulomb2d/orbits/period_map.hpp"
#include "coulomb2d/solve.hpp"

namespace coulomb2d::continuation {

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// The scenes at the parameter values asked for most recently (a corrector asks for the same p
// again and again; the scene reader re-reads the TOML text each time otherwise).
class SceneCache {
public:
  explicit SceneCache(const SceneAt& at) : at_(at) {}
  const Scene& get(double p) {
    for (auto& e : entries_)
      if (e.p == p) return e.scene;
    Entry e{p, at_(p)}; // may throw SceneError
    if (entries_.size() >= 4) entries_.erase(entries_.begin());
    entries_.push_back(std::move(e));
    return entries_.back().scene;
  }

private:
  struct Entry {
    double p;
    Scene scene;
  };
  const SceneAt& at_;
  std::vector<Entry> entries_;
};

class OrbitProblem : public Problem {
public:
  OrbitProblem(const SceneAt& at, const OrbitBranchOptions& o, bool line, double section_phase)
      : scenes_(at), o_(o), line_(line), phase_(section_phase) {}

  int dimension() const override { return line_ ? 2 : 4; }

  std::int64_t rhs_calls = 0;

  // The scene at p, its period and section time, and the line direction of a line branch.
  struct At {
    const Scene* scene = nullptr;
    double T = 0.0, t_s = 0.0;
    Vec2 d{};
    std::string why;
  };
  At at(double p) {
    At a;
    try {
      a.scene = &scenes_.get(p);
    } catch (const std::exception& e) {
      a.why = "the scene at p = " + num(p) + ": " + e.what();
      return a;
    }
    const auto T = statistics_period(*a.scene);
    if (!T) {
      a.why = "the scene at p = " + num(p) + " has no common forcing period";
      a.scene = nullptr;
      return a;
    }
    a.T = *T;
    a.t_s = phase_ * a.T;
    if (line_) {
      const auto d = collinear_direction(*a.scene);
      if (!d) {
        a.why = "the scene at p = " + num(p) + " is not collinear: the line branch ends";
        a.scene = nullptr;
        return a;
      }
      a.d = *d;
    }
    return a;
  }

  State unpack(const Vector& u, const At& a) const {
    if (line_) return make_state(u[0] * a.d, u[1] * a.d);
    return {u[0], u[1], u[2], u[3]};
  }
  Vector pack(const State& s, const At& a) const {
    if (line_) return {dot(a.d, position(s)), dot(a.d, velocity(s))};
    return {s[0], s[1], s[2], s[3]};
  }

  double rtol(const Scene& s) const { return o_.rtol.value_or(effective_rtol(s.run)); }
  double atol(const Scene& s) const { return o_.rtol ? *o_.rtol / 100.0 : effective_atol(s.run); }

  orbits::PeriodMapResult map(const At& a, const Vector& u, bool jacobian) {
    orbits::PeriodMapOptions po;
    po.rtol = rtol(*a.scene);
    po.atol = atol(*a.scene);
    po.jacobian = jacobian;
    orbits::PeriodMapResult r = orbits::period_map(*a.scene, a.t_s, unpack(u, a), a.T, po);
    rhs_calls += r.stats.rhs_calls;
    return r;
  }

  // P(u; p) packed, without the Jacobian (the differences in p).
  std::optional<Vector> image(double p, const Vector& u, std::string& why) {
    const At a = at(p);
    if (!a.scene) {
      why = a.why;
      return std::nullopt;
    }
    const auto r = map(a, u, false);
    if (!r.ok) {
      why = "the period map at p = " + num(p) + ": " + r.message;
      return std::nullopt;
    }
    return pack(r.state, a);
  }

  Evaluation evaluate(const Vector& u, double p, Derivatives d) override {
    Evaluation e;
    const At a = at(p);
    if (!a.scene) {
      e.message = a.why;
      return e;
    }
    const auto r = map(a, u, d != Derivatives::none);
    if (!r.ok) {
      e.message = "the period map at p = " + num(p) + ": " + r.message;
      return e;
    }
    if (d != Derivatives::none) last_ = Evaluated{u, p, r};
    const int n = dimension();
    const Vector Pu = pack(r.state, a);
    e.residual.resize(n);
    for (int i = 0; i < n; ++i) e.residual[i] = Pu[i] - u[i];
    if (d != Derivatives::none) {
      e.jacobian.assign(n * (n + 1), 0.0);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          e.jacobian[i * (n + 1) + j] =
              (line_ ? r.inline_block[i][j] : r.jacobian[i][j]) - (i == j ? 1.0 : 0.0);
      if (d == Derivatives::all) {
        // G_p = dP/dp by a forward difference (backward where the scene reader refuses p + h):
        // step sqrt(rtol) (1 + |p|), truncation and P's own error rtol/h both ~ sqrt(rtol). G_p
        // only enters the corrector's chord matrix and the tangent (the predictor, the fold's
        // sign): its error slows the corrector, it does not move the corrected point, which
        // solves G = 0 to the residual tolerance whatever G_p is. One evaluation of P, not two.
        const double h = std::sqrt(rtol(*a.scene)) * (1.0 + std::abs(p));
        std::string why_plus, why_minus;
        auto plus = image(p + h, u, why_plus);
        std::optional<Vector> minus;
        if (!plus) minus = image(p - h, u, why_minus);
        for (int i = 0; i < n; ++i) {
          double g;
          if (plus)
            g = ((*plus)[i] - Pu[i]) / h;
          else if (minus)
            g = (Pu[i] - (*minus)[i]) / h;
          else {
            e.message = "dP/dp at p = " + num(p) + ": " + why_plus;
            return e;
          }
          e.jacobian[i * (n + 1) + n] = g;
        }
      }
    }
    e.ok = true;
    return e;
  }

  double residual_tolerance(const Vector& u, double p) const override {
    // the orbit solver's: P's own error rtol (1 + |s|) (orbits/periodic_orbit.hpp)
    double s2 = 0.0;
    for (double v : u) s2 += v * v;
    const double r = o_.rtol.value_or(last_rtol_);
    (void)p;
    return r * (1.0 + std::sqrt(s2));
  }

  // The orbit solver from the branch's state: the description of the point.
  orbits::PeriodicOrbit orbit_at(const At& a, const Vector& u, double p) {
    orbits::OrbitOptions oo;
    oo.initial_guess = unpack(u, a);
    oo.section_time = a.t_s;
    // the corrector's last evaluation was at this point: its monodromy is Newton's first
    if (last_ && last_->u == u && last_->p == p) oo.initial_map = last_->map;
    oo.rtol = o_.rtol;
    oo.transverse_sizes = o_.transverse_sizes;
    oo.samples = true;
    orbits::PeriodicOrbit orb = orbits::periodic_orbit(*a.scene, oo);
    rhs_calls += orb.stats.rhs_calls;
    return orb;
  }

  static std::string not_found(double p, const orbits::PeriodicOrbit& orb) {
    return "the orbit solver at p = " + num(p) + ": " + std::string(orbits::to_string(orb.status)) +
           ", " + orb.message;
  }

  Observation observe(const Vector& u, double p) override {
    Observation ob;
    const At a = at(p);
    if (!a.scene) {
      ob.message = a.why;
      return ob;
    }
    orbits::PeriodicOrbit orb = orbit_at(a, u, p);
    if (!orb.converged) {
      ob.message = not_found(p, orb);
      return ob;
    }
    OrbitPoint pt;
    pt.param = p;
    describe(*a.scene, orb, pt);
    ob.ok = true;
    ob.label = static_cast<int>(std::lround(pt.stops_per_period));
    ob.tests = {pt.spectral_radius - 1.0};
    ob.payload = std::move(pt);
    return ob;
  }

  std::optional<Vector> solve_at(double p, const Vector& guess, std::string& why) override {
    const At a = at(p);
    if (!a.scene) {
      why = a.why;
      return std::nullopt;
    }
    const orbits::PeriodicOrbit orb = orbit_at(a, guess, p);
    if (!orb.converged) {
      why = not_found(p, orb);
      return std::nullopt;
    }
    return pack(orb.section_state, a);
  }

  static void describe(const Scene& scene, const orbits::PeriodicOrbit& orb, OrbitPoint& pt) {
    pt.period = orb.period;
    pt.stops_per_period = orb.stops_per_period;
    pt.stick_fraction = orb.stick_fraction;
    pt.multipliers = orb.multipliers;
    pt.spectral_radius = orb.spectral_radius;
    pt.stable = orb.stable;
    pt.critical = std::string(orbits::to_string(orb.critical));
    pt.line = orb.line.has_value();
    pt.differentiable = orb.differentiable;
    pt.differentiable_reason = orb.differentiable_reason;
    pt.section_state = orb.section_state;
    pt.section_time = orb.section_time;
    pt.fixed_point = orb.fixed_point;
    pt.residual = orb.residual;
    pt.newton_iterations = orb.newton_iterations;
    measure_orbit(scene, orb, pt);
  }

  void set_rtol(double r) { last_rtol_ = r; }

private:
  struct Evaluated { // the last evaluation with the Jacobian
    Vector u;
    double p;
    orbits::PeriodMapResult map;
  };
  std::optional<Evaluated> last_;
  SceneCache scenes_;
  const OrbitBranchOptions& o_;
  bool line_;
  double phase_;
  double last_rtol_ = 1e-12;
};

// The section as a fraction of the period: the orbit solver's (t0, or the middle of the longest
// slide when the orbit is stuck at t0: periodic_orbit.hpp, "Sections"), kept along the branch.
double section_phase(const orbits::PeriodicOrbit& orb) {
  return orb.period > 0.0 ? orb.section_time / orb.period : 0.0;
}

std::string special_kind(const SpecialPoint& s, const OrbitPoint& lo, const OrbitPoint& hi) {
  switch (s.kind) {
  case SpecialKind::label:
    return "stop_count";
  case SpecialKind::fold:
    return "fold";
  case SpecialKind::branch:
    return "branch_point";
  case SpecialKind::test: {
    // A crossing whose refined bracket also changes the number of stops: the multipliers jump
    // across the unit circle with the orbit's structure (Shaw's orbit at Omega 0.6325: radius
    // 1.64 -> 0.09 where a stop ceases to stick), no multiplier passes through it.
    if (lo.stops_per_period != hi.stops_per_period) return "nonsmooth_crossing";
    // the multiplier nearest the unit circle on the bracket's unstable side
    const OrbitPoint& u = lo.spectral_radius > hi.spectral_radius ? lo : hi;
    if (u.multipliers.empty()) return "unit_multiplier";
    std::complex<double> m = u.multipliers.front();
    for (const auto& c : u.multipliers)
      if (std::abs(std::abs(c) - 1.0) < std::abs(std::abs(m) - 1.0)) m = c;
    if (std::abs(m.imag()) > 1e-9 * std::abs(m)) return "neimark_sacker";
    return m.real() > 0.0 ? "unit_multiplier" : "period_doubling";
  }
  }
  return "?";
}

} // namespace

OrbitBranch continue_orbits(const SceneAt& scene_at, const OrbitBranchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  OrbitBranch out;
  const auto finish = [&] {
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(out);
  };
  // The first orbit: Newton from a marching run at p = from.
  Scene first;
  try {
    first = scene_at(options.from);
  } catch (const std::exception& e) {
    out.message = "at p = " + num(options.from) + " (the first point): " + e.what();
    return finish();
  }
  out.model = std::string(to_string(first.run.model));
  orbits::OrbitOptions oo;
  oo.rtol = options.rtol;
  oo.warmup_periods = options.warmup_periods;
  oo.transverse_sizes = {};
  oo.samples = false;
  const orbits::PeriodicOrbit orb0 = orbits::periodic_orbit(first, oo);
  out.rhs_calls += orb0.stats.rhs_calls;
  if (!orb0.converged) {
    out.message = "at p = " + num(options.from) + " (the first point): the orbit solver: " +
                  std::string(orbits::to_string(orb0.status)) + ", " + orb0.message;
    return finish();
  }
  out.line = orb0.line.has_value();
  OrbitProblem problem(scene_at, options, out.line, section_phase(orb0));
  problem.set_rtol(options.rtol.value_or(effective_rtol(first.run)));
  Vector u0;
  if (out.line)
    u0 = {dot(*orb0.line, position(orb0.section_state)),
          dot(*orb0.line, velocity(orb0.section_state))};
  else
    u0 = {orb0.section_state[0], orb0.section_state[1], orb0.section_state[2],
          orb0.section_state[3]};

  Options co;
  co.from = options.from;
  co.to = options.to;
  co.ds_max = options.step;
  co.max_points = options.max_points;
  co.parameter_tolerance = options.parameter_tolerance;
  co.refine = options.refine;
  const Branch b = continue_branch(problem, u0, co);
  out.complete = b.complete;
  out.message = b.message;
  out.stats = b.stats;
  out.rhs_calls += problem.rhs_calls;
  for (const BranchPoint& p : b.points) {
    OrbitPoint pt = std::any_cast<const OrbitPoint&>(p.observation.payload);
    pt.fallback = p.fallback;
    out.points.push_back(std::move(pt));
  }
  for (const SpecialPoint& s : b.special) {
    OrbitSpecialPoint o;
    o.param = s.p;
    o.bracket = s.bracket;
    o.resolved = s.resolved;
    o.message = s.message;
    o.after = s.after;
    const bool have = s.lo.observation.payload.has_value() && s.hi.observation.payload.has_value();
    if (have) {
      const auto& lo = std::any_cast<const OrbitPoint&>(s.lo.observation.payload);
      const auto& hi = std::any_cast<const OrbitPoint&>(s.hi.observation.payload);
      o.kind = special_kind(s, lo, hi);
      o.stops_before = lo.stops_per_period;
      o.stops_after = hi.stops_per_period;
      o.radius_before = lo.spectral_radius;
      o.radius_after = hi.spectral_radius;
    } else {
      const auto& lo = std::any_cast<const OrbitPoint&>(b.points[s.after].observation.payload);
      const auto& hi = std::any_cast<const OrbitPoint&>(
          b.points[s.after + 1 < b.points.size() ? s.after + 1 : s.after].observation.payload);
      o.kind = special_kind(s, lo, hi);
      o.stops_before = lo.stops_per_period;
      o.stops_after = hi.stops_per_period;
      o.radius_before = lo.spectral_radius;
      o.radius_after = hi.spectral_radius;
    }
    out.special_points.push_back(std::move(o));
  }
  return finish();
}

} // namespace coulomb2d::continuation
