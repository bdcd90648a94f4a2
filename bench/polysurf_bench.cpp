// polysurf_bench — the exact ridge polynomial P (thesis Thm. 14) by jetridge (FLINT) and by
// Singular, side by side, from the same formulas.
//
//   cmake --build build --target polysurf_bench
//   build/bench/polysurf_bench [SURFACE] [--reps R] [--turning] [--singular PATH] [--json FILE]
//
// SURFACE defaults to examples/bezier44_height.surf (the thesis's (4,4) Bezier patch).
// jetridge: ridge_curve() without self-check (the same work as the Singular script) and with
// the exact self-check, R repetitions each, medians of wall time.
// Singular (Debian package `singular`, used only here): a generated script computes, in the
// ring 0,(u,v),dp, e f g, N = Phi_u ^ Phi_v, A B C D, det I, p2, X_u X_v Y_u Y_v, a b a' b',
// P = 2(a'b - ab'), P / det I^k (k = the power jetridge divided out) and cleardenom, R times in
// each of R Singular processes (interleaved with jetridge's repetitions), timing the second
// (warm) of two computations with rtimer (microseconds, wall); the process is also timed as a
// whole, and an empty session (start-up alone). Singular's P is checked to be jetridge's: same number
// of terms and degrees, and the same value (up to sign) at two rational points.
// --turning also times Q (Thm. 15) on both sides the same way.
#include <jetridge/polysurf.hpp>

#include <nlohmann/json.hpp>

#include <time.h>
#include <unistd.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace ps = jetridge::polysurf;
using json = nlohmann::json;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// FLINT's pretty string of a rational polynomial is valid Singular input ("3/20*u^2*v - ...").
std::string singular_poly(const ps::QPoly& p) { return p.is_zero() ? "0" : p.str(); }

// The script: the same formulas as src/polysurf/ridge.cpp, in Singular.
std::string singular_script(const ps::Surface& s, int reps, int detI_power_P, bool turning, int detI_power_Q) {
  std::ostringstream o;
  o << "system(\"--ticks-per-sec\", 1000000);\n"
       "ring r = 0,(u,v),dp;\n"
       "option(redSB);\n"
       "poly X = " << singular_poly(s.x) << ";\n"
       "poly Y = " << singular_poly(s.y) << ";\n"
       "poly Z = " << singular_poly(s.z) << ";\n";
  o << "poly xu, yu, zu, xv, yv, zv, xuu, yuu, zuu, xuv, yuv, zuv, xvv, yvv, zvv;\n"
       "poly e, f, g, n1, n2, n3, l, m, nn, A, B, C, D, J, S, T, p2, Ju, Jv, p2u, p2v, Xu, Xv, Yu, Yv;\n"
       "poly a, b, ap, bp, P;\n"
       "poly Uuu, Uuv, Uvv, Vuu, Vuv, Vvv, pp, q, rr, q2p2, alpha, beta, Q;\n"
       "int k; int t0; int t1; int c0; int c1;\n";
  o << "for (k = 1; k <= " << reps << "; k++) {\n"
       "  t0 = rtimer; c0 = timer;\n"
       "  xu = diff(X,u); yu = diff(Y,u); zu = diff(Z,u); xv = diff(X,v); yv = diff(Y,v); zv = diff(Z,v);\n"
       "  xuu = diff(xu,u); yuu = diff(yu,u); zuu = diff(zu,u);\n"
       "  xuv = diff(xu,v); yuv = diff(yu,v); zuv = diff(zu,v);\n"
       "  xvv = diff(xv,v); yvv = diff(yv,v); zvv = diff(zv,v);\n"
       "  e = xu*xu + yu*yu + zu*zu; f = xu*xv + yu*yv + zu*zv; g = xv*xv + yv*yv + zv*zv;\n"
       "  n1 = yu*zv - zu*yv; n2 = zu*xv - xu*zv; n3 = xu*yv - yu*xv;\n"
       "  l = n1*xuu + n2*yuu + n3*zuu; m = n1*xuv + n2*yuv + n3*zuv; nn = n1*xvv + n2*yvv + n3*zvv;\n"
       "  A = g*l - f*m; B = g*m - f*nn; C = e*m - f*l; D = e*nn - f*m; J = e*g - f*f;\n"
       "  S = A + D; T = A - D; p2 = T*T + 4*B*C;\n"
       "  Ju = diff(J,u); Jv = diff(J,v); p2u = diff(p2,u); p2v = diff(p2,v);\n"
       "  Xu = 2*J*diff(S,u) - 3*S*Ju; Xv = 2*J*diff(S,v) - 3*S*Jv;\n"
       "  Yu = J*p2u - 3*p2*Ju; Yv = J*p2v - 3*p2*Jv;\n"
       "  a = T*Xv - 2*B*Xu - Yv; b = T*Yv - 2*B*Yu - p2*Xv;\n"
       "  ap = T*Xu + Yu + 2*C*Xv; bp = T*Yu + p2*Xu + 2*C*Yv;\n"
       "  P = 2*(ap*b - a*bp);\n";
  if (detI_power_P > 0) o << "  P = P / (J^" << detI_power_P << ");\n";
  o << "  P = cleardenom(P);\n"
       "  t1 = rtimer; c1 = timer;\n"
       "  print(\"TIME_P \" + string(t1 - t0));\n"
       "  print(\"CPU_P \" + string(c1 - c0));\n";
  if (turning) {
    o << "  t0 = rtimer; c0 = timer;\n"
         "  Uuu = 2*J*diff(Xu,u) - 5*Ju*Xu; Uuv = 2*J*diff(Xu,v) - 5*Jv*Xu; Uvv = 2*J*diff(Xv,v) - 5*Jv*Xv;\n"
         "  Vuu = 2*p2*J*diff(Yu,u) - (J*p2u + 5*p2*Ju)*Yu;\n"
         "  Vuv = 2*p2*J*diff(Yu,v) - (J*p2v + 5*p2*Jv)*Yu;\n"
         "  Vvv = 2*p2*J*diff(Yv,v) - (J*p2v + 5*p2*Jv)*Yv;\n"
         "  pp = -2*B; q = T; rr = 2*C; q2p2 = q*q + p2;\n"
         "  alpha = p2*(Uuu*pp*pp + 2*Uuv*pp*q + Uvv*q2p2) - 2*(Vuv*pp + Vvv*q);\n"
         "  beta = Vuu*pp*pp + 2*Vuv*pp*q + Vvv*q2p2 - 2*p2*p2*(Uuv*pp + Uvv*q);\n"
         "  Q = (alpha*alpha*p2 - beta*beta) / (B*B);\n";
    if (detI_power_Q > 0) o << "  Q = Q / (J^" << detI_power_Q << ");\n";
    o << "  Q = cleardenom(Q);\n"
         "  t1 = rtimer; c1 = timer;\n"
         "  print(\"TIME_Q \" + string(t1 - t0));\n"
         "  print(\"CPU_Q \" + string(c1 - c0));\n";
  }
  o << "}\n"
       "print(\"SIZE_P \" + string(size(P)) + \" \" + string(deg(P)) + \" \" + string(deg(P, intvec(1,0))) + \" \" + "
       "string(deg(P, intvec(0,1))));\n"
       "print(\"VALUE_P1 \" + string(subst(subst(P, u, 1/3), v, 2/7)));\n"
       "print(\"VALUE_P2 \" + string(subst(subst(P, u, -5/4), v, 3/11)));\n";
  if (turning)
    o << "print(\"SIZE_Q \" + string(size(Q)) + \" \" + string(deg(Q)));\n"
         "print(\"VALUE_Q1 \" + string(subst(subst(Q, u, 1/3), v, 2/7)));\n";
  o << "quit;\n";
  return o.str();
}

// Runs `Singular -q script`, returning stdout; wall time of the process in *seconds.
std::string run_singular(const std::string& singular, const std::string& script_path, double* seconds) {
  const std::string command = "'" + singular + "' -q --no-rc '" + script_path + "' 2>&1";
  const double t0 = now();
  std::FILE* p = ::popen(command.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + singular);
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = ::pclose(p);
  *seconds = now() - t0;
  if (status != 0) throw std::runtime_error("Singular failed (status " + std::to_string(status) + "):\n" + out);
  return out;
}

std::multimap<std::string, std::string> parse_lines(const std::string& out) {
  std::multimap<std::string, std::string> m;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t sp = line.find(' ');
    if (sp != std::string::npos) m.emplace(line.substr(0, sp), line.substr(sp + 1));
  }
  return m;
}

std::vector<double> times_of(const std::multimap<std::string, std::string>& m, const std::string& key) {
  std::vector<double> t;
  for (auto [it, end] = m.equal_range(key); it != end; ++it) t.push_back(std::stod(it->second) * 1e-6);
  return t;
}

// Singular's value (a rational "n/d" or "n") equals ours up to sign?
bool same_up_to_sign(const std::string& singular_value, const ps::Rational& ours) {
  std::optional<ps::Rational> s = ps::Rational::parse(singular_value);
  return s && (*s == ours || *s == -ours);
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a;
  f >> a;
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  std::string surface_path = std::string(JETRIDGE_SOURCE_DIR) + "/examples/bezier44_height.surf";
  std::string singular = "Singular", json_path;
  int reps = 7;
  bool turning = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--reps") reps = std::max(1, std::atoi(value().c_str()));
    else if (a == "--singular") singular = value();
    else if (a == "--json") json_path = value();
    else if (a == "--turning") turning = true;
    else if (a == "-h" || a == "--help") {
      std::printf("usage: polysurf_bench [SURFACE] [--reps R] [--turning] [--singular PATH] [--json FILE]\n");
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    } else {
      surface_path = a;
    }
  }

  const ps::Surface surface = ps::read_surface_file(surface_path);
  std::printf("polysurf_bench: %s (total degree %ld), %d repetitions, load average %s\n", surface_path.c_str(),
              surface.total_degree(), reps, load_average().c_str());

  // Warm-up, and the exponents of det I that jetridge divides out (the script divides by the same).
  ps::ComputeOptions none, exact;
  none.check = ps::SelfCheck::none;
  exact.check = ps::SelfCheck::exact;
  ps::RidgeCurve r = ps::ridge_curve(surface, none);
  ps::TurningCurve t;
  if (turning) t = ps::turning_curve(r, none);
  const ps::PolyStats st = ps::stats(r.P);

  char dir_template[] = "/tmp/polysurf_bench-XXXXXX";
  if (!::mkdtemp(dir_template)) {
    std::perror("mkdtemp");
    return 1;
  }
  // Each Singular process computes twice and reports the second (warm) repetition.
  const std::string script_path = std::string(dir_template) + "/ridge.sing";
  {
    std::ofstream f(script_path);
    f << singular_script(surface, 2, r.detI_power, turning, turning ? t.detI_power : 0);
  }
  const std::string empty_path = std::string(dir_template) + "/empty.sing";
  {
    std::ofstream f(empty_path);
    f << "quit;\n";
  }

  // Interleaved repetitions: jetridge (no check, exact check, Q), then one Singular process.
  std::vector<double> t_none, t_exact, t_q, s_p, s_q, s_process, s_startup, c_none, c_q, sc_p, sc_q;
  std::string out;
  try {
    for (int k = 0; k < reps; ++k) {
      double t0 = now(), c0 = cpu_now();
      r = ps::ridge_curve(surface, none);
      t_none.push_back(now() - t0);
      c_none.push_back(cpu_now() - c0);
      t0 = now();
      ps::RidgeCurve checked = ps::ridge_curve(surface, exact);
      t_exact.push_back(now() - t0);
      if (turning) {
        t0 = now();
        c0 = cpu_now();
        t = ps::turning_curve(r, none);
        t_q.push_back(now() - t0);
        c_q.push_back(cpu_now() - c0);
      }
      double process = 0, startup = 0;
      out = run_singular(singular, script_path, &process);
      run_singular(singular, empty_path, &startup);
      s_process.push_back(process);
      s_startup.push_back(startup);
      const auto lines = parse_lines(out);
      const std::vector<double> p = times_of(lines, "TIME_P"), q = times_of(lines, "TIME_Q");
      if (p.empty()) throw std::runtime_error("no timing from Singular:\n" + out);
      s_p.push_back(p.back());
      if (!q.empty()) s_q.push_back(q.back());
      const std::vector<double> cp = times_of(lines, "CPU_P"), cq = times_of(lines, "CPU_Q");
      if (!cp.empty()) sc_p.push_back(cp.back());
      if (!cq.empty()) sc_q.push_back(cq.back());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "polysurf_bench: %s\n(install Singular: apt-get install singular; or pass --singular PATH)\n",
                 e.what());
    return 1;
  }
  std::remove(script_path.c_str());
  std::remove(empty_path.c_str());
  ::rmdir(dir_template);
  const double process_seconds = median(s_process), startup_seconds = median(s_startup);

  const auto lines = parse_lines(out);
  // Agreement.
  bool agree = false;
  {
    const auto size = lines.find("SIZE_P");
    std::ostringstream ours;
    ours << st.terms << ' ' << st.total_degree << ' ' << st.degree_u << ' ' << st.degree_v;
    const bool same_size = size != lines.end() && size->second == ours.str();
    const auto v1 = lines.find("VALUE_P1"), v2 = lines.find("VALUE_P2");
    agree = same_size && v1 != lines.end() && v2 != lines.end() &&
            same_up_to_sign(v1->second, r.P.evaluate(ps::Rational(1, 3), ps::Rational(2, 7))) &&
            same_up_to_sign(v2->second, r.P.evaluate(ps::Rational(-5, 4), ps::Rational(3, 11)));
    if (!agree) std::fprintf(stderr, "polysurf_bench: Singular's P differs from jetridge's:\n%s\n", out.c_str());
  }
  bool agree_q = true;
  if (turning) {
    const auto v = lines.find("VALUE_Q1");
    agree_q = v != lines.end() && same_up_to_sign(v->second, t.Q.evaluate(ps::Rational(1, 3), ps::Rational(2, 7)));
    if (!agree_q) std::fprintf(stderr, "polysurf_bench: Singular's Q differs from jetridge's\n");
  }

  const double m_none = median(t_none), m_exact = median(t_exact), m_sing = median(s_p);
  std::printf("P: %ld terms, total degree %ld (u %ld, v %ld), coefficients up to %ld digits; Singular's P %s\n",
              st.terms, st.total_degree, st.degree_u, st.degree_v, st.max_coeff_digits,
              agree ? "is the same" : "DIFFERS");
  std::printf("%-44s %12s\n", "P = 2(a'b - ab') / det I^k, primitive", "median [s]");
  std::printf("%-44s %12.4f\n", "jetridge (FLINT), no self-check", m_none);
  std::printf("%-44s %12.4f\n", "jetridge (FLINT), exact self-check", m_exact);
  std::printf("%-44s %12.4f\n", "Singular, same formulas (rtimer)", m_sing);
  std::printf("%-44s %12.4f   (2 repetitions + start-up)\n", "Singular process, wall", process_seconds);
  std::printf("%-44s %12.4f\n", "Singular start-up alone", startup_seconds);
  std::printf("ratio Singular / jetridge: %.1fx (no check), %.1fx (exact check)\n", m_sing / m_none, m_sing / m_exact);
  const double mc_none = median(c_none), mc_sing = sc_p.empty() ? 0 : median(sc_p);
  std::printf("CPU time: jetridge %.4f s, Singular %.4f s (timer), ratio %.1fx\n", mc_none, mc_sing, mc_sing / mc_none);
  json j = {{"surface", surface_path},
            {"reps", reps},
            {"load_average", load_average()},
            {"P", {{"terms", st.terms}, {"total_degree", st.total_degree}, {"degree_u", st.degree_u},
                   {"degree_v", st.degree_v}, {"max_coeff_digits", st.max_coeff_digits}}},
            {"singular_agrees", agree},
            {"jetridge_seconds", m_none},
            {"jetridge_checked_seconds", m_exact},
            {"singular_seconds", m_sing},
            {"singular_process_seconds", process_seconds},
            {"singular_startup_seconds", startup_seconds},
            {"ratio", m_sing / m_none},
            {"jetridge_cpu_seconds", mc_none},
            {"singular_cpu_seconds", mc_sing}};
  if (turning && !s_q.empty()) {
    const ps::PolyStats sq = ps::stats(t.Q);
    const double mq = median(t_q), msq = median(s_q);
    std::printf("Q: %ld terms, total degree %ld; Singular's Q %s\n", sq.terms, sq.total_degree,
                agree_q ? "is the same" : "DIFFERS");
    std::printf("%-44s %12.4f\n", "Q from P's data: jetridge, no self-check", mq);
    std::printf("%-44s %12.4f\n", "Q from P's data: Singular (rtimer)", msq);
    std::printf("ratio Singular / jetridge for Q: %.1fx\n", msq / mq);
    const double mcq = median(c_q), mcsq = sc_q.empty() ? 0 : median(sc_q);
    std::printf("CPU time for Q: jetridge %.4f s, Singular %.4f s, ratio %.1fx\n", mcq, mcsq, mcsq / mcq);
    j["Q"] = {{"terms", sq.terms}, {"total_degree", sq.total_degree}, {"jetridge_seconds", mq},
              {"singular_seconds", msq}, {"singular_agrees", agree_q}, {"jetridge_cpu_seconds", mcq},
              {"singular_cpu_seconds", mcsq}};
  }
  if (!json_path.empty()) std::ofstream(json_path) << j.dump(2) << "\n";
  return agree && agree_q ? 0 : 1;
}
