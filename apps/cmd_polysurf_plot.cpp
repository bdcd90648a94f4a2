// jetridge polysurf plot SURFACE --resolution N -o PLOT.png --json PIXELS.json: the certified
// plot of the ridge curve P = 0 (thesis §7.8, Fig. 7.3) on the normalized domain, coloured by a
// certified Sign_ridge (polysurf_plot.hpp).
#include "commands.hpp"
#include "polysurf_cli.hpp"

#include <jetridge/polysurf_plot.hpp>
#include <jetridge/polysurf_umbilics.hpp>
#include <jetridge/render.hpp>
#include <jetridge/warnings.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <memory>
#include <stdexcept>

namespace {

namespace ps = jetridge::polysurf;
using Clock = std::chrono::steady_clock;

struct PlotArgs {
  std::string surface, png, json, check = "modular";
  int resolution = 256, threads = 0, pixel_size = 0, refinements = 40;
  bool umbilics = false;
};

// Colours of the picture (RGB).
struct Rgb {
  std::uint8_t r, g, b;
};
Rgb colour_of(ps::PixelColour c) {
  switch (c) {
    case ps::PixelColour::none: return {255, 255, 255};
    case ps::PixelColour::blue: return {20, 60, 230};
    case ps::PixelColour::red: return {225, 25, 25};
    case ps::PixelColour::both: return {190, 0, 190};
    case ps::PixelColour::undecided: return {0, 0, 0};
    case ps::PixelColour::uncoloured: return {110, 110, 110};
  }
  return {0, 0, 0};
}

// One picture pixel per plot pixel (times `scale`), u to the right and v upward.
jetridge::RgbImage picture(const ps::CertifiedPlot& plot, int scale) {
  const int n = plot.resolution;
  jetridge::RgbImage img;
  img.width = img.height = n * scale;
  img.pixels.assign(static_cast<std::size_t>(img.width) * img.height * 3, 255);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const ps::PixelColour c = plot.colour(i, j);
      if (c == ps::PixelColour::none) continue;
      const Rgb rgb = colour_of(c);
      for (int y = 0; y < scale; ++y)
        for (int x = 0; x < scale; ++x) {
          const std::size_t row = static_cast<std::size_t>(n - 1 - j) * scale + y;
          std::uint8_t* p = &img.pixels[3 * (row * img.width + static_cast<std::size_t>(i) * scale + x)];
          p[0] = rgb.r, p[1] = rgb.g, p[2] = rgb.b;
        }
    }
  return img;
}

// An umbilic of the overlay: its certified box on the normalized domain [0, 1]^2 and the range of
// pixels the box meets (exact: floors of n times its rational corners).
struct UmbilicMark {
  ps::Umbilic umbilic;   // box in the surface's own domain
  ps::Rational s0, s1, t0, t1;  // the box on [0, 1]^2
  long i0, i1, j0, j1;
};

long pixel_index(const ps::Rational& x, int n) {
  ps::Integer k;
  fmpz_mul_si(k.get(), x.num(), n);
  fmpz_fdiv_q(k.get(), k.get(), x.den());
  return std::clamp<long>(fmpz_get_si(k.get()), 0, n - 1);
}

std::vector<UmbilicMark> umbilic_marks(const ps::UmbilicSet& set, const ps::Domain& d, int n) {
  std::vector<UmbilicMark> out;
  const ps::Rational wu = d.u1 - d.u0, wv = d.v1 - d.v0;
  for (const ps::Umbilic& m : set.umbilics) {
    UmbilicMark k{m, (m.box.u0 - d.u0) / wu, (m.box.u1 - d.u0) / wu, (m.box.v0 - d.v0) / wv,
                  (m.box.v1 - d.v0) / wv, 0, 0, 0, 0};
    k.i0 = pixel_index(k.s0, n), k.i1 = pixel_index(k.s1, n);
    k.j0 = pixel_index(k.t0, n), k.j1 = pixel_index(k.t1, n);
    out.push_back(std::move(k));
  }
  return out;
}

// Rings around the umbilics (drawn over the plot; positions rounded for display only): green for
// 3-ridge umbilics, yellow for 1-ridge ones (the thesis's Fig. 7.4), grey when unclassified.
void draw_umbilics(jetridge::RgbImage& img, const std::vector<UmbilicMark>& marks) {
  const double r_out = std::max(5.0, img.width / 90.0), r_in = r_out - std::max(2.0, r_out / 4);
  for (const UmbilicMark& m : marks) {
    const Rgb rgb = m.umbilic.ridges == 3 ? Rgb{0, 170, 0} : m.umbilic.ridges == 1 ? Rgb{235, 190, 0} : Rgb{128, 128, 128};
    const double cx = (m.s0 + m.s1).to_double() / 2 * img.width;
    const double cy = (1 - (m.t0 + m.t1).to_double() / 2) * img.height;
    for (int y = std::max(0, static_cast<int>(cy - r_out) - 1); y <= std::min(img.height - 1, static_cast<int>(cy + r_out) + 1); ++y)
      for (int x = std::max(0, static_cast<int>(cx - r_out) - 1); x <= std::min(img.width - 1, static_cast<int>(cx + r_out) + 1); ++x) {
        const double dx = x + 0.5 - cx, dy = y + 0.5 - cy, r2 = dx * dx + dy * dy;
        if (r2 > r_out * r_out || r2 < r_in * r_in) continue;
        std::uint8_t* p = &img.pixels[3 * (static_cast<std::size_t>(y) * img.width + x)];
        p[0] = rgb.r, p[1] = rgb.g, p[2] = rgb.b;
      }
  }
}

nlohmann::json umbilics_json(const ps::UmbilicSet& set, const std::vector<UmbilicMark>& marks) {
  nlohmann::json list = nlohmann::json::array();
  for (const UmbilicMark& m : marks) {
    nlohmann::json j = {{"u_box_exact", {m.umbilic.box.u0.str(), m.umbilic.box.u1.str()}},
                        {"v_box_exact", {m.umbilic.box.v0.str(), m.umbilic.box.v1.str()}},
                        {"pixels", {{"i", {m.i0, m.i1}}, {"j", {m.j0, m.j1}}}}};
    if (m.umbilic.ridges != 0)
      j["ridges"] = m.umbilic.ridges;
    else
      j["ridges"] = nullptr;
    list.push_back(std::move(j));
  }
  return {{"complex", set.complex_solutions}, {"real", set.real_solutions}, {"in_domain", set.in_domain},
          {"list", std::move(list)}};
}

// The JSON report, with "lit" one [i, j, colour] triple per line (the rest indented as usual).
std::string report(nlohmann::json head, const ps::CertifiedPlot& plot) {
  std::string text = head.dump(2);
  text.pop_back();  // the closing brace
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  text += ",\n  \"lit\": [";
  bool first = true;
  for (const ps::LitPixel& p : plot.lit_pixels()) {
    text += first ? "\n    [" : ",\n    [";
    text += std::to_string(p.i) + ", " + std::to_string(p.j) + ", \"" + ps::to_string(p.colour) + "\"]";
    first = false;
  }
  text += first ? "]\n}\n" : "\n  ]\n}\n";
  return text;
}

// "fibres done" on stderr every 2 s once the plot has run for a second.
class FibreProgress {
 public:
  void operator()(long done, long total) {
    const double s = std::chrono::duration<double>(Clock::now() - start_).count();
    if (s < next_ || done == total) return;
    std::fprintf(stderr, "jetridge polysurf plot: %ld/%ld fibres (%.0f s)\n", done, total, s);
    std::fflush(stderr);
    next_ = s + 2;
  }

 private:
  Clock::time_point start_ = Clock::now();
  double next_ = 1;
};

void run_plot(const PlotArgs& a) {
  if (a.resolution < 1 || a.resolution > ps::max_plot_resolution)
    throw std::invalid_argument("--resolution must be between 1 and " + std::to_string(ps::max_plot_resolution) +
                                ", got " + std::to_string(a.resolution));
  if (a.threads < 0) throw std::invalid_argument("--threads must be >= 0");
  if (a.refinements < 0 || a.refinements > 1000) throw std::invalid_argument("--refinements must be in 0..1000");
  if (a.png.empty() && a.json.empty()) throw std::invalid_argument("nothing to write: give -o PLOT.png and/or --json");
  const int scale = a.pixel_size > 0 ? a.pixel_size : std::max(1, 512 / a.resolution);
  const long long side = static_cast<long long>(a.resolution) * scale;
  if (side * side > jetridge::max_picture_pixels)
    throw std::invalid_argument("--pixel-size " + std::to_string(scale) + " too large at resolution " +
                                std::to_string(a.resolution) + " (a picture of " + std::to_string(side) + "^2 pixels)");

  const auto start = Clock::now();
  ps::Surface surface;
  ps::RidgeCurve r;
  {
    polysurf_cli::StepTicker ticker;
    ps::ComputeOptions options;
    options.check = polysurf_cli::parse_check(a.check);
    options.progress = ticker.callback();
    ticker.step("reading " + a.surface);
    surface = polysurf_cli::read_surface(a.surface);
    try {
      r = ps::ridge_curve(surface, options);
    } catch (const ps::SurfaceError& e) {
      throw ps::SurfaceError(a.surface + ": " + e.what());
    }
    ticker.step("");
  }
  const double seconds_P = std::chrono::duration<double>(Clock::now() - start).count();

  // The exact umbilics (--umbilics), on their own thread while the plot runs; a failure of their
  // method is reported and the plot still written.
  struct UmbilicResult {
    ps::UmbilicSet set;
    std::string error;
  };
  std::unique_ptr<polysurf_cli::StepTicker> umbilic_ticker;  // outlives `pending`, which waits for the thread
  std::future<UmbilicResult> pending;
  if (a.umbilics) {
    umbilic_ticker = std::make_unique<polysurf_cli::StepTicker>();
    pending = std::async(std::launch::async, [&surface, ticker = umbilic_ticker.get()] {
      const ps::ThreadCacheRelease release;  // the thread ends with the task
      UmbilicResult u;
      ps::UmbilicOptions uo;
      uo.progress = ticker->callback();
      try {
        u.set = ps::umbilics(surface, uo);
      } catch (const ps::UmbilicError& e) {
        u.error = e.what();
      }
      ticker->step("");
      return u;
    });
  }

  ps::PlotOptions po;
  po.resolution = a.resolution;
  po.threads = a.threads;
  po.colour_refinements = a.refinements;
  FibreProgress progress;
  po.progress = [&progress](long done, long total) { progress(done, total); };
  const ps::CertifiedPlot plot = ps::certified_plot(r, surface.domain, po);

  ps::UmbilicSet umbilics;
  std::vector<UmbilicMark> marks;
  std::string umbilic_error;
  if (pending.valid()) {
    UmbilicResult u = pending.get();  // rethrows anything but UmbilicError
    umbilic_ticker.reset();
    umbilics = std::move(u.set);
    umbilic_error = std::move(u.error);
    if (umbilic_error.empty())
      marks = umbilic_marks(umbilics, surface.domain, plot.resolution);
    else
      print_warning("polysurf plot", jetridge::warning("umbilics-not-overlaid", a.surface + ": " + umbilic_error));
  }
  const double seconds_umbilics = umbilics.seconds;
  const double total = std::chrono::duration<double>(Clock::now() - start).count();

  if (!a.png.empty()) {
    jetridge::RgbImage img = picture(plot, scale);
    draw_umbilics(img, marks);
    jetridge::write_png(a.png, img);
  }
  if (!a.json.empty()) {
    const ps::PlotTimes& t = plot.seconds;
    nlohmann::json j = {
        {"surface", a.surface},
        {"kind", polysurf_cli::kind_name(surface.kind)},
        {"resolution", plot.resolution},
        {"domain",
         {{"u", {surface.domain.u0.str(), surface.domain.u1.str()}},
          {"v", {surface.domain.v0.str(), surface.domain.v1.str()}}}},
        {"pixel", "(i, j) = [i/n, (i+1)/n] x [j/n, (j+1)/n] of the normalized domain [0,1]^2, i along u, j along v"},
        {"colours",
         "blue / red: every root of P on the pixel's boundary certified blue / red (Sign_ridge, Def. 15); both: all "
         "certified, some blue and some red; undecided: some root's colour not certified"},
        {"fibres", plot.fibres},
        {"vanishing_fibres", plot.vanishing_fibres},
        {"roots", plot.roots},
        {"grid_roots", plot.grid_roots},
        {"descartes_tests", plot.descartes_tests},
        {"refined_roots", plot.refined_roots},
        {"threads", plot.threads},  // used (--threads 0: all cores)
        {"counts",
         {{"lit", plot.lit_pixels().size()},
          {"blue", plot.count(ps::PixelColour::blue)},
          {"red", plot.count(ps::PixelColour::red)},
          {"both", plot.count(ps::PixelColour::both)},
          {"undecided", plot.count(ps::PixelColour::undecided)}}},
        {"P", polysurf_cli::stats_json(r.P)},
        {"seconds",
         {{"ridge_curve", seconds_P},
          {"setup", t.setup},
          {"restriction", t.restriction},
          {"square_free", t.square_free},
          {"isolation", t.isolation},
          {"location", t.location},
          {"sign_restriction", t.sign_restriction},
          {"colouring", t.colouring},
          {"plot_wall", t.wall},
          {"umbilics", seconds_umbilics},  // on its own thread, during the plot
          {"total", total}}},
        {"seconds_note", "stages summed over threads; plot_wall and total are elapsed"},
    };
    if (a.umbilics) {
      if (umbilic_error.empty())
        j["umbilics"] = umbilics_json(umbilics, marks);
      else
        j["umbilics"] = {{"error", umbilic_error}};
    }
    jetridge::write_file_atomic(a.json, report(std::move(j), plot));
  }
  std::printf("plot %dx%d: %zu lit pixels (blue %ld, red %ld, both %ld, undecided %ld), %ld roots on %ld fibres, "
              "%.2f s (P %.2f s, plot %.2f s)%s%s%s%s\n",
              plot.resolution, plot.resolution, plot.lit_pixels().size(), plot.count(ps::PixelColour::blue),
              plot.count(ps::PixelColour::red), plot.count(ps::PixelColour::both),
              plot.count(ps::PixelColour::undecided), plot.roots, plot.fibres, total, seconds_P, plot.seconds.wall,
              a.png.empty() ? "" : " -> ", a.png.c_str(), a.json.empty() ? "" : " -> ", a.json.c_str());
}

}  // namespace

void register_polysurf_plot_command(CLI::App* polysurf) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* c = polysurf->add_subcommand(
      "plot",
      "Certified plot of the ridge curve P = 0 (thesis §7.8, Fig. 7.3): at resolution N, every fibre u = i/N and "
      "v = j/N of the normalized domain [0,1]^2 is solved exactly (square-free part, Descartes root isolation, "
      "exact signs at the grid points); a pixel is lit iff P = 0 meets its boundary (a root on a side lights the "
      "pixels sharing it, a root at a grid corner the pixels around it). Lit pixels are coloured by a certified "
      "Sign_ridge: blue, red, both (certified roots of both colours on its boundary) or undecided (black: a root "
      "whose colour could not be certified, near umbilics and purple points).");
  c->footer(
      "PNG colours: blue, red, magenta (both), black (undecided) on white. N is 1.." +
      std::to_string(ps::max_plot_resolution) +
      "; a component of P = 0 inside one pixel, meeting no grid line, is not seen (Def. 19's n > n'). "
      "The JSON's seconds: ridge_curve (P), then the plot's stages summed over threads, plot_wall and total elapsed.");
  c->add_option("SURFACE", a->surface, "Surface file (examples/*.surf)")->check(polysurf_cli::surface_file())->required();
  c->add_option("-n,--resolution", a->resolution, "N: N x N pixels over the domain")
      ->check(cli_checks::integer(1, ps::max_plot_resolution, "pixels"))
      ->capture_default_str();
  c->add_option("-o,--output", a->png, "PNG picture: white background, u to the right, v upward")
      ->check(cli_checks::output({".png"}));
  c->add_option("--json", a->json,
                "JSON: resolution, domain, fibres, roots, counts per colour, seconds per stage, and lit pixels as "
                "[i, j, colour], pixel (i, j) = [i/N, (i+1)/N] x [j/N, (j+1)/N], i along u")
      ->check(cli_checks::output({".json"}));
  c->add_option("--threads", a->threads, "Threads (0: all cores); the plot does not depend on it")
      ->check(polysurf_cli::threads())
      ->capture_default_str();
  c->add_option("--pixel-size", a->pixel_size,
                "Picture pixels per plot pixel, 0..8192 (0: max(1, 512 / N)); the picture at most 8192^2 pixels")
      ->check(cli_checks::integer(0, 8192, "picture pixels"))
      ->capture_default_str();
  c->add_option("--refinements", a->refinements,
                "Bisections of a root's interval when its colour is undecided, before reporting it undecided")
      ->check(cli_checks::integer(0, 1000))
      ->capture_default_str();
  c->add_flag("--umbilics", a->umbilics,
              "Overlay the exact umbilics (as 'polysurf umbilics'): rings on the PNG, green 3-ridge, yellow 1-ridge; "
              "in the JSON with their exact boxes and the pixels the boxes meet");
  c->add_option("--check", a->check, "Self-check of P's identities: exact, modular (default, fast), none")
      ->check(cli_checks::choice({"exact", "modular", "none"}))
      ->capture_default_str();
  c->callback([a] { run_plot(*a); });
}
