// Reading jetridge's own outputs back for the viewer (view.hpp): the ridge report (JSON) and
// the per-vertex quantities (CSV or binary PLY of `jetridge curvature`).
#include <jetridge/io.hpp>
#include <jetridge/view.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace jetridge {

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  if (!in.good() && !in.eof()) throw InputError(path + ": read error");
  return s.str();
}

std::array<double, 3> point3(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3) throw std::invalid_argument("a point is not [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

RidgeType ridge_type_of(const std::string& s) {
  if (s == "elliptic") return RidgeType::elliptic;
  if (s == "hyperbolic") return RidgeType::hyperbolic;
  if (s == "mixed") return RidgeType::mixed;
  throw std::invalid_argument("unknown ridge type '" + s + "'");
}

// Where a column of the CSV (or a PLY property) goes in a MongeForm.
double* field(MongeForm& m, const std::string& name) {
  static const char* vec[] = {"nx", "ny", "nz", "d1x", "d1y", "d1z", "d2x", "d2y", "d2z"};
  for (int i = 0; i < 9; ++i)
    if (name == vec[i]) return i < 3 ? &m.n[i] : i < 6 ? &m.d1[i - 3] : &m.d2[i - 6];
  if (name == "x" || name == "y" || name == "z") return &m.origin[name[0] - 'x'];
  if (name == "k1") return &m.k1;
  if (name == "k2") return &m.k2;
  if (name.size() == 2 && name[0] == 'b' && name[1] >= '0' && name[1] <= '3') return &m.b[name[1] - '0'];
  if (name.size() == 2 && name[0] == 'c' && name[1] >= '0' && name[1] <= '4') return &m.c[name[1] - '0'];
  if (name == "P1") return &m.P1;
  if (name == "P2") return &m.P2;
  if (name == "cond") return &m.condition;
  if (name == "sigma_min") return &m.sigma_min;
  return nullptr;
}

double parse_cell(std::string_view s) {
  if (s == "nan" || s == "NaN" || s == "-nan") return std::numeric_limits<double>::quiet_NaN();
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) throw std::invalid_argument("'" + std::string(s) + "' is not a number");
  return v;
}

std::vector<MongeForm> read_csv(const std::string& path, const std::string& text, std::size_t vertices) {
  std::vector<MongeForm> out(vertices);
  for (MongeForm& m : out) set_nan(m), m.flags = 0;
  std::size_t pos = 0, row = 0, line_no = 1;
  auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    line = std::string_view(text).substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    return true;
  };
  std::string_view line;
  if (!next_line(line)) throw InputError(path + ": empty file");
  std::vector<std::string> names;
  for (std::size_t a = 0; a <= line.size();) {
    std::size_t b = line.find(',', a);
    if (b == std::string_view::npos) b = line.size();
    names.emplace_back(line.substr(a, b - a));
    a = b + 1;
  }
  if (std::find(names.begin(), names.end(), "k1") == names.end() || std::find(names.begin(), names.end(), "k2") == names.end())
    throw InputError(path + ": line 1: not a jetridge curvature CSV (no k1, k2 columns)");
  while (next_line(line)) {
    ++line_no;
    if (line.empty()) continue;
    if (row >= vertices)
      throw InputError(path + ": more rows than the mesh's " + std::to_string(vertices) + " vertices");
    MongeForm& m = out[row++];
    std::size_t a = 0;
    for (std::size_t c = 0; c < names.size(); ++c) {
      std::size_t b = line.find(',', a);
      if (b == std::string_view::npos) b = line.size();
      if (a > line.size()) throw InputError(path + ": line " + std::to_string(line_no) + ": too few columns");
      const std::string_view cell = line.substr(a, b - a);
      a = b + 1;
      try {
        if (names[c] == "flags") {
          m.flags = static_cast<std::uint32_t>(parse_cell(cell));
        } else if (double* f = field(m, names[c])) {
          *f = parse_cell(cell);
        }
      } catch (const std::invalid_argument& e) {
        throw InputError(path + ": line " + std::to_string(line_no) + ": column " + names[c] + ": " + e.what());
      }
    }
  }
  if (row != vertices)
    throw InputError(path + ": " + std::to_string(row) + " rows for the mesh's " + std::to_string(vertices) + " vertices");
  return out;
}

std::vector<MongeForm> read_ply(const std::string& path, const std::string& bytes, std::size_t vertices) {
  const std::size_t end = bytes.find("end_header\n");
  if (bytes.rfind("ply\n", 0) != 0 || end == std::string::npos) throw InputError(path + ": not a PLY file");
  std::istringstream header(bytes.substr(0, end));
  std::string line, element;
  struct Prop {
    std::string name;
    int size;
    char kind;  // 'd' double, 'f' float, 'u' unsigned, 'i' signed
  };
  std::vector<Prop> props;
  std::size_t count = 0;
  bool binary_le = false;
  while (std::getline(header, line)) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "format") {
      std::string f;
      w >> f;
      binary_le = f == "binary_little_endian";
    } else if (key == "element") {
      w >> element;
      if (element == "vertex") w >> count;
    } else if (key == "property" && element == "vertex") {
      std::string type, name;
      w >> type >> name;
      if (type == "list") throw InputError(path + ": a list property on vertices: not a jetridge curvature PLY");
      const std::pair<const char*, Prop> types[] = {
          {"double", {"", 8, 'd'}}, {"float64", {"", 8, 'd'}}, {"float", {"", 4, 'f'}}, {"float32", {"", 4, 'f'}},
          {"uchar", {"", 1, 'u'}},  {"uint8", {"", 1, 'u'}},   {"char", {"", 1, 'i'}},  {"int8", {"", 1, 'i'}},
          {"ushort", {"", 2, 'u'}}, {"uint16", {"", 2, 'u'}},  {"short", {"", 2, 'i'}}, {"int16", {"", 2, 'i'}},
          {"uint", {"", 4, 'u'}},   {"uint32", {"", 4, 'u'}},  {"int", {"", 4, 'i'}},   {"int32", {"", 4, 'i'}}};
      bool known = false;
      for (const auto& [t, p] : types)
        if (type == t) props.push_back({name, p.size, p.kind}), known = true;
      if (!known) throw InputError(path + ": unknown PLY type '" + type + "'");
    }
  }
  if (!binary_le) throw InputError(path + ": only binary little-endian PLY (as jetridge curvature writes) is read");
  if (count != vertices)
    throw InputError(path + ": " + std::to_string(count) + " vertices for the mesh's " + std::to_string(vertices));
  bool has_k = false;
  std::size_t stride = 0;
  for (const Prop& p : props) stride += p.size, has_k |= p.name == "k1";
  if (!has_k) throw InputError(path + ": not a jetridge curvature PLY (no k1 property)");
  const std::size_t body = end + 11;
  if (bytes.size() < body + stride * count) throw InputError(path + ": file truncated");
  std::vector<MongeForm> out(vertices);
  const char* p = bytes.data() + body;
  for (std::size_t v = 0; v < vertices; ++v) {
    MongeForm& m = out[v];
    set_nan(m);
    m.flags = 0;
    for (const Prop& q : props) {
      double x = 0;
      if (q.kind == 'd') {
        std::memcpy(&x, p, 8);
      } else if (q.kind == 'f') {
        float f;
        std::memcpy(&f, p, 4);
        x = f;
      } else {
        std::uint64_t u = 0;
        for (int k = q.size - 1; k >= 0; --k) u = u << 8 | static_cast<unsigned char>(p[k]);
        if (q.kind == 'i' && q.size < 8 && (u >> (8 * q.size - 1))) u |= ~std::uint64_t{0} << (8 * q.size);
        x = q.kind == 'i' ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
      }
      p += q.size;
      if (q.name == "flags") m.flags = static_cast<std::uint32_t>(x);
      else if (q.name == "degree") m.degree = static_cast<int>(x);
      else if (double* f = field(m, q.name)) *f = x;
    }
  }
  return out;
}

}  // namespace

RidgeReport read_ridge_report(const std::string& path) {
  const std::string text = read_all(path);
  RidgeReport r;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object() || !j.contains("ridge_lines")) throw std::invalid_argument("not a jetridge ridge report (no ridge_lines)");
    r.model_size = j.value("model_size", 0.0);
    for (const auto& u : j.value("umbilics", nlohmann::json::array())) {
      Umbilic m;
      m.position = point3(u.at("position"));
      m.index = u.value("index", 0.0);
      const std::string type = u.value("type", "lemon");
      m.kind = type == "star" ? UmbilicKind::star : type == "monstar" ? UmbilicKind::monstar : UmbilicKind::lemon;
      m.ridges = u.value("ridges", 1);
      m.symmetric = u.value("symmetric", false);
      m.triangle = u.value("triangle", -1);
      m.k1_minus_k2 = u.value("k1_minus_k2", 0.0);
      r.umbilics.push_back(std::move(m));
    }
    for (const auto& l : j.at("ridge_lines")) {
      RidgeLine line;
      line.color = l.at("color").get<std::string>() == "red" ? RidgeColor::red : RidgeColor::blue;
      line.type = ridge_type_of(l.at("type").get<std::string>());
      line.closed = l.value("closed", false);
      line.crest = l.value("crest", false);
      line.length = l.value("length", 0.0);
      line.strength = l.value("strength", 0.0);
      line.sharpness = l.value("sharpness", 0.0);
      if (l.contains("umbilics") && l["umbilics"].is_array() && l["umbilics"].size() == 2)
        for (int e = 0; e < 2; ++e) line.umbilics[e] = l["umbilics"][e].is_number() ? l["umbilics"][e].get<index_t>() : -1;
      for (const auto& p : l.at("points")) {
        const auto q = point3(p);
        line.points.insert(line.points.end(), q.begin(), q.end());
      }
      if (l.contains("segment_types"))
        for (const auto& t : l["segment_types"]) line.segment_types.push_back(ridge_type_of(t.get<std::string>()));
      r.lines.push_back(std::move(line));
    }
    for (const char* key : {"purple_points", "turning_points"})
      for (const auto& p : j.value(key, nlohmann::json::array()))
        (key[0] == 'p' ? r.purple_points : r.turning_points).push_back(point3(p));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": not a JSON ridge report (" + e.what() + ")");
  } catch (const std::exception& e) {
    throw InputError(path + ": " + e.what());
  }
  return r;
}

std::vector<MongeForm> read_quantities(const std::string& path, std::size_t vertices) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".csv" && ext != ".ply") throw InputError(path + ": quantities must be a .csv or .ply of jetridge curvature");
  const std::string bytes = read_all(path);
  return ext == ".csv" ? read_csv(path, bytes, vertices) : read_ply(path, bytes, vertices);
}

}  // namespace jetridge
