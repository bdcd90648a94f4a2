// The whole certified topology of a surface with the choice of fibres (polysurf_topology.hpp):
// what `jetridge polysurf topology` and Python's polysurf.topology both call.
#include <jetridge/polysurf_topology.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include <jetridge/polysurf_roots.hpp>

#include <flint/fmpz_mpoly_factor.h>
#include <flint/fmpz_poly.h>

#include <chrono>
#include <new>
#include <stdexcept>
#include <string>

namespace jetridge::polysurf {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A refusal the other choice of fibres may remove: carries the reason to the next attempt.
struct OtherFibres {
  std::string why;
};

// §7.3.1 asks for a reduced ridge curve (its real singular points isolated): a repeated factor
// of P with real points in D is a whole curve of singular points (e.g. a doubled line of a
// ruled Bézier patch). A repeated line outside D does no harm; a repeated factor in both
// variables is refused, as its real points cannot be excluded cheaply.
void check_reduced(const ZPoly& P, const Domain& d) {
  struct Factors {
    fmpz_mpoly_factor_t f;
    Factors() { fmpz_mpoly_factor_init(f, zctx()); }
    ~Factors() { fmpz_mpoly_factor_clear(f, zctx()); }
  } fac;
  if (!fmpz_mpoly_factor_squarefree(fac.f, P.get(), zctx())) return;
  for (slong i = 0; i < fac.f->num; ++i) {
    if (fmpz_cmp_ui(fac.f->exp + i, 1) <= 0) continue;
    ZPoly g;
    fmpz_mpoly_set(g.get(), fac.f->poly + i, zctx());
    const slong du = fmpz_mpoly_degree_si(g.get(), var_u, zctx()), dv = fmpz_mpoly_degree_si(g.get(), var_v, zctx());
    std::string where = " in D";
    if (du == 0 || dv == 0) {  // lines u = const or v = const: their real roots in D decide
      fmpz_poly_t h;
      fmpz_poly_init(h);
      g.restrict_to(h, du == 0 ? var_u : var_v, Rational(0));
      const bool in_d = !(du == 0 ? real_roots(h, d.v0, d.v1) : real_roots(h, d.u0, d.u1)).empty();
      fmpz_poly_clear(h);
      if (!in_d) continue;
      where = du == 0 ? " (lines v = const through D)" : " (lines u = const through D)";
    }
    std::string name = g.str();
    if (name.size() > 80) name = name.substr(0, 77) + "...";
    throw TopologyError("the ridge curve is not reduced: P has the factor (" + name + ")^" +
                        std::to_string(fmpz_get_si(fac.f->exp + i)) + where +
                        ", a curve of singular points of P (not generic, §7.3.1): the method of chapter 7 cannot "
                        "follow the ridges along it; perturb the surface's coefficients or control points slightly");
  }
}

// One attempt in the fibres v = const of `s` (the surface, or its parameters exchanged).
// Returns normally when complete or stopped by a limit (out.complete says which); throws
// OtherFibres when the reason is removable, else the refusal itself.
void attempt(const Surface& s, const SurfaceTopologyOptions& o, std::string& stage,
             SurfaceTopology& out) {
  const auto progress = [&](std::string_view name) {
    stage = name;
    if (o.progress) o.progress(name);
  };
  // §7.3.1: a property of the surface, which no choice of fibres removes; so is a study point
  // on the domain's boundary (a property of the domain chosen).
  const auto surface_property = [](const std::string& what) {
    return what.find("§7.3.1") != std::string::npos || what.find("the domain's boundary") != std::string::npos;
  };
  const auto stop = [&](const std::string& reason, const std::string& when) {
    out.complete = false;
    out.stopped_reason = reason;
    out.stopped_stage = stage;
    out.stopped_when = when;
  };
  RidgeCurve r;
  try {
    try {
      ComputeOptions co;
      co.progress = progress;
      const Clock::time_point t = Clock::now();
      r = ridge_curve(s, co);
      out.seconds.emplace_back("ridge_curve", since(t));

      if (o.deadline && Clock::now() > *o.deadline) {
        stage = "the study points";
        return stop("time limit", "before the study points");
      }
      StudyOptions so;
      so.width = o.width;
      so.threads = o.threads;
      so.progress = progress;
      so.memory_bytes = o.memory_bytes;
      if (o.deadline) so.deadline = *o.deadline;  // checked inside every stage
      out.study = study_points(s, so);
    } catch (const UmbilicError& e) {
      if (surface_property(e.what())) throw;
      throw OtherFibres{std::string("study points: ") + e.what()};
    } catch (const StudyError& e) {
      if (surface_property(e.what())) throw StudyError(std::string("study points: ") + e.what());
      throw OtherFibres{std::string("study points: ") + e.what()};
    }
    out.has_study = true;
    for (const auto& [name, sys] : {std::pair{"S_u", &out.study.S_u}, {"S_p", &out.study.S_p},
                                    {"S_c", &out.study.S_c}, {"S_b", &out.study.S_b}})
      out.seconds.emplace_back(name, sys->seconds);
    // Stopped inside the study points: the systems done so far are kept.
    if (!out.study.stopped.empty()) {
      stage = out.study.stopped_stage;
      if (out.study.stopped_by_memory) {
        out.stopped_message = out.study.stopped;
        return stop("memory limit", "during " + stage);
      }
      return stop("time limit", "during " + stage);
    }
    if (o.deadline && Clock::now() > *o.deadline) {
      stage = "the topology";
      return stop("time limit", "before the topology");
    }
  } catch (const std::bad_alloc&) {
    out.has_study = out.study.S_u.computed;
    return stop("out of memory", "during " + stage);
  }
  TopologyOptions to;
  to.progress = progress;
  to.deadline = o.deadline;
  to.memory_bytes = o.memory_bytes;
  try {
    out.graph = ridge_topology(r, s.domain, out.study, to);
  } catch (const TopologyTimeout& e) {
    stage = e.stage;
    out.graph = e.partial;
    out.has_graph = true;
    if (e.memory) out.stopped_message = e.what();
    return stop(e.memory ? "memory limit" : "time limit", "during " + stage);
  } catch (const TopologyError& e) {
    if (surface_property(e.what())) throw TopologyError(std::string("topology: ") + e.what());
    throw OtherFibres{std::string("topology: ") + e.what()};
  } catch (const std::bad_alloc&) {
    return stop("out of memory", "during " + stage);
  }
  out.complete = true;
  out.has_graph = true;
}

}  // namespace

SurfaceTopology surface_topology(const Surface& surface, const SurfaceTopologyOptions& options) {
  const Clock::time_point start = Clock::now();
  SurfaceTopology out;
  std::string stage = "the ridge curve", first_failure;
  for (int k = 0; k < 2; ++k) {
    const bool exchanged = k == 1;
    out = SurfaceTopology{};
    try {
      if (!exchanged) {
        attempt(surface, options, stage, out);
      } else {
        try {
          attempt(with_parameters_exchanged(surface), options, stage, out);
        } catch (const TopologyError& e) {
          // A property of the surface found in the exchanged fibres: the same check on the
          // points in (u, v) words it with the surface's own coordinates.
          if (out.has_study) {
            exchange_parameters(out.study);
            try {
              ridge_study_boxes(out.study, surface.domain);
            } catch (const TopologyError& w) {
              throw TopologyError(std::string("topology: ") + w.what());
            }
          }
          throw;
        }
        if (out.has_study) exchange_parameters(out.study);
        if (out.has_graph) exchange_parameters(out.graph);
        out.fibres_choice = first_failure;
      }
    } catch (const OtherFibres& f) {
      // A non-reduced ridge curve fails in every projection (a common factor of P and P_u, a
      // fibre where the system vanishes): checked here, off the path of surfaces that succeed
      // (the square-free factorization of a large P takes seconds).
      if (!exchanged) {
        try {
          check_reduced(ridge_curve(surface).P, surface.domain);
        } catch (const TopologyError& e) {
          throw TopologyError(std::string("topology: ") + e.what());
        }
      }
      if (exchanged)
        throw TopologyError("with the fibres v = const: " + first_failure + "; with the fibres u = const: " + f.why);
      first_failure = f.why;
      continue;
    }
    break;
  }
  out.seconds.emplace_back("regularize", out.graph.seconds.regularize);
  out.seconds.emplace_back("study_fibres", out.graph.seconds.study_fibres);
  out.seconds.emplace_back("intermediate_fibres", out.graph.seconds.intermediate_fibres);
  out.seconds.emplace_back("connect", out.graph.seconds.connect);
  out.seconds.emplace_back("total", since(start));
  return out;
}

}  // namespace jetridge::polysurf
