// The JSON report of a ridge run (ridge_io.hpp).
#include <jetridge/io.hpp>
#include <jetridge/ridge_io.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace jetridge {

namespace {

using json = nlohmann::ordered_json;

json point(const double* p) { return json::array({p[0], p[1], p[2]}); }

const char* filter_name(RidgeFilter f) {
  switch (f) {
    case RidgeFilter::strength: return "strength";
    case RidgeFilter::sharpness: return "sharpness";
    default: return "none";
  }
}

json options_json(const RidgeRunInfo& info) {
  const EstimateOptions& f = info.fit;
  const NeighborhoodRule rule = resolved_neighborhood(f);
  json nb = {{"kind", rule.kind == NeighborhoodRule::Kind::rings     ? "rings"
                      : rule.kind == NeighborhoodRule::Kind::exactly ? "exactly"
                      : rule.kind == NeighborhoodRule::Kind::radius  ? "radius"
                                                                     : "more than"}};
  if (rule.kind == NeighborhoodRule::Kind::rings) nb["rings"] = rule.rings;
  else if (rule.kind == NeighborhoodRule::Kind::radius) nb["radius"] = rule.radius;
  else nb["points"] = rule.count;
  const RidgeOptions& r = info.ridges;
  return {{"jets",
           {{"degree", f.jet.degree},
            {"monge_degree", f.jet.monge_degree},
            {"fit", f.jet.scheme == FitScheme::interpolation ? "interp" : "approx"},
            {"frame", f.jet.frame == FitFrame::axis ? "axis" : "pca"},
            {"neighborhood", nb},
            {"max_condition", f.jet.max_condition}}},
          {"ridges",
           {{"tag", r.tag},
            {"umbilic_patch", r.umbilic_patch},
            {"filter", filter_name(r.filter)},
            {"threshold", r.threshold},
            {"crest", r.crest},
            {"umbilics", r.umbilics == UmbilicMethod::regions ? "regions" : "thesis"},
            {"resolution", r.resolution},
            {"gap_noise", r.gap_noise}}},
          {"threads", r.threads}};
}

// Indented like dump(2), except that arrays of scalars (a point, a list of names) stay on
// one line: a ridge line's points read one per line.
void pretty(std::string& out, const json& v, int depth) {
  const auto scalar = [](const json& x) { return !x.is_structured(); };
  const std::string pad(2 * (depth + 1), ' '), close_pad(2 * depth, ' ');
  if (v.is_object() && !v.empty()) {
    out += "{\n";
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += pad + json(it.key()).dump() + ": ";
      pretty(out, it.value(), depth + 1);
    }
    out += "\n" + close_pad + "}";
  } else if (v.is_array() && !v.empty() && !std::all_of(v.begin(), v.end(), scalar)) {
    out += "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out += ",\n";
      out += pad;
      pretty(out, v[i], depth + 1);
    }
    out += "\n" + close_pad + "]";
  } else if (v.is_array()) {
    out += "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out += ", ";
      out += v[i].dump();
    }
    out += "]";
  } else {
    out += v.dump();
  }
}

}  // namespace

std::string ridge_report_json(const RidgeReport& report, const RidgeRunInfo& info) {
  json j;
  j["input"] = info.input;
  j["vertices"] = info.vertices;
  j["faces"] = info.faces;
  j["model_size"] = report.model_size;
  j["odd_triangles"] = report.odd_triangles;
  if (info.scale.samples > 0) {
    const ScaleChoice& c = info.scale;
    json curve = json::array();
    for (const auto& st : c.curve) curve.push_back({st.radius, st.residual, st.points});
    j["scale"] = {{"mean_edge", c.mean_edge},
                  {"noise", c.noise},
                  {"noise_per_edge", c.mean_edge > 0 ? c.noise / c.mean_edge : 0.0},
                  {"radius", c.radius},
                  {"radius_per_edge", c.mean_edge > 0 ? c.radius / c.mean_edge : 0.0},
                  {"mean_points", c.mean_points},
                  {"at_largest_radius", c.at_max},
                  {"gap_noise_median", c.gap_noise_median},
                  {"gap_noise_q99", c.gap_noise_q99},
                  {"b_noise_median", c.b_noise_median},
                  {"samples", c.samples},
                  {"residual_by_radius", curve}};
  }
  {
    double sum = 0;
    for (const Umbilic& u : report.umbilics) sum += u.index;
    json warnings = json::array();
    for (const std::string& w : info.warnings) warnings.push_back(w);
    for (const std::string& w : report.warnings) warnings.push_back(w);
    j["consistency"] = {{"closed", report.closed},
                        {"euler_characteristic", report.euler_characteristic},
                        {"umbilic_index_sum", sum},
                        {"singular_triangles", report.singular_triangles},
                        {"cancelled_groups", report.cancelled_groups}};
    if (!report.closed)
      j["consistency"]["note"] = "the mesh is not closed: Poincare-Hopf relates the indices to the Euler characteristic "
                                 "only with the field's turning along the boundary, so no sum is expected";
    j["warnings"] = warnings;
  }
  if (!info.point_cloud_surface.empty()) {
    json surface = json::object();
    for (const auto& [name, v] : info.point_cloud_surface) {
      if (v == std::floor(v) && std::abs(v) < 9e15) surface[name] = static_cast<std::int64_t>(v);  // counts
      else surface[name] = v;
    }
    j["point_cloud_surface"] = std::move(surface);
  }

  // Counts first: what a reader looks for before the lists.
  json counts;
  std::size_t kinds[3] = {}, index_plus = 0, index_minus = 0;
  for (const Umbilic& u : report.umbilics) {
    ++kinds[static_cast<int>(u.kind) % 3];
    (u.index < 0 ? index_minus : index_plus)++;
  }
  double index_sum = 0.5 * static_cast<double>(index_plus) - 0.5 * static_cast<double>(index_minus);
  counts["umbilics"] = {{"total", report.umbilics.size()},
                        {"lemon", kinds[0]},
                        {"monstar", kinds[1]},
                        {"star", kinds[2]},
                        {"index_sum", index_sum}};
  json lines_count = json::object();
  for (const char* c : {"blue", "red"})
    for (const char* t : {"elliptic", "hyperbolic", "mixed"}) lines_count[std::string(c) + " " + t] = 0;
  std::size_t closed = 0, crest = 0, points = 0;
  for (const RidgeLine& l : report.lines) {
    lines_count[std::string(to_string(l.color)) + " " + to_string(l.type)] =
        lines_count[std::string(to_string(l.color)) + " " + to_string(l.type)].get<std::size_t>() + 1;
    closed += l.closed;
    crest += l.crest;
    points += l.num_points();
  }
  counts["ridge_lines"] = {{"total", report.lines.size()}, {"closed", closed}, {"crest", crest}, {"points", points}};
  counts["ridge_lines"].update(lines_count);
  counts["purple_points"] = report.purple_points.size();
  counts["turning_points"] = report.turning_points.size();
  j["counts"] = counts;

  json umbilics = json::array();
  for (std::size_t i = 0; i < report.umbilics.size(); ++i) {
    const Umbilic& u = report.umbilics[i];
    json o = {{"id", i},
              {"position", point(u.position.data())},
              {"index", u.index},
              {"type", to_string(u.kind)},
              {"ridges", u.ridges}};
    if (u.ridges == 3) o["symmetric"] = u.symmetric;
    o["triangle"] = u.triangle;
    o["k1_minus_k2"] = u.k1_minus_k2;
    o["patch_size"] = u.patch.size();
    umbilics.push_back(std::move(o));
  }
  j["umbilics"] = std::move(umbilics);

  json lines = json::array();
  for (std::size_t i = 0; i < report.lines.size(); ++i) {
    const RidgeLine& l = report.lines[i];
    json pts = json::array();
    for (std::size_t p = 0; p < l.num_points(); ++p) pts.push_back(point(&l.points[3 * p]));
    json ends = json::array();
    for (index_t u : l.umbilics) ends.push_back(u >= 0 ? json(u) : json(nullptr));
    json o = {{"id", i},
              {"color", to_string(l.color)},
              {"type", to_string(l.type)}};
    if (l.type != RidgeType::mixed) o["class"] = ridge_class_name(ridge_class(l.color, l.type));
    o["closed"] = l.closed;
    o["crest"] = l.crest;
    o["umbilics"] = std::move(ends);
    o["num_points"] = l.num_points();
    o["length"] = l.length;
    o["strength"] = l.strength;
    o["sharpness"] = l.sharpness;
    if (std::isfinite(l.significance)) o["significance"] = l.significance;
    if (l.type == RidgeType::mixed) {
      json types = json::array();
      for (std::size_t s = 0; s < ridge_segment_count(l); ++s) types.push_back(to_string(ridge_segment_type(l, s)));
      o["segment_types"] = std::move(types);
    }
    o["points"] = std::move(pts);
    lines.push_back(std::move(o));
  }
  j["ridge_lines"] = std::move(lines);

  json purple = json::array(), turning = json::array();
  for (const auto& p : report.purple_points) purple.push_back(point(p.data()));
  for (const auto& p : report.turning_points) turning.push_back(point(p.data()));
  j["purple_points"] = std::move(purple);
  j["turning_points"] = std::move(turning);

  json timings = json::object();
  double total = 0;
  for (const auto* stages : {&info.timings_s_before, &report.timings_s, &info.timings_s_after})
    for (const auto& [name, s] : *stages) {
      timings[name] = s;
      total += s;
    }
  timings["total"] = total;
  j["timings_s"] = std::move(timings);
  j["options"] = options_json(info);
  if (report.threads > 0) j["options"]["threads"] = report.threads;  // used, not asked (0: all cores)

  std::string out;
  pretty(out, j, 0);
  return out + "\n";
}

void write_ridge_report(const std::string& path, const RidgeReport& report, const RidgeRunInfo& info) {
  write_file_atomic(path, ridge_report_json(report, info));
}

}  // namespace jetridge
