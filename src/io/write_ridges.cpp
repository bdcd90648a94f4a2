// Ridge lines and umbilics as polylines: VTK legacy polydata, OBJ, PLY (ridge_io.hpp).
#include <jetridge/io.hpp>
#include <jetridge/ridge_io.hpp>

#include "atomic_file.hpp"
#include "number_text.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <span>
#include <stdexcept>

namespace jetridge {

// ---------------------------------------------------------------- classes and segments

const char* ridge_class_name(int c) {
  static constexpr const char* names[] = {"blue elliptic", "blue hyperbolic", "red elliptic", "red hyperbolic"};
  return c >= 0 && c < 4 ? names[c] : "unknown";
}

Rgb8 ridge_class_rgb(int c) { return c >= 0 && c < 4 ? palette::ridge_class[c] : palette::missing; }

Rgb8 umbilic_rgb(UmbilicKind k) {
  switch (k) {
    case UmbilicKind::lemon: return palette::lemon;
    case UmbilicKind::monstar: return palette::monstar;
    default: return palette::star;
  }
}

std::size_t ridge_segment_count(const RidgeLine& line) {
  const std::size_t n = line.num_points();
  if (n < 2) return 0;
  if (!line.closed) return n - 1;
  const double* p = line.points.data();
  const double* q = p + 3 * (n - 1);
  const bool repeats = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  return repeats ? n - 1 : n;
}

RidgeType ridge_segment_type(const RidgeLine& line, std::size_t s) {
  if (s < line.segment_types.size() && line.segment_types[s] != RidgeType::mixed) return line.segment_types[s];
  return line.type == RidgeType::mixed ? RidgeType::elliptic : line.type;
}

std::vector<RidgeRun> ridge_runs(const RidgeReport& report) {
  std::vector<RidgeRun> runs;
  for (std::size_t l = 0; l < report.lines.size(); ++l) {
    const RidgeLine& line = report.lines[l];
    if (line.points.size() % 3 != 0)
      throw std::invalid_argument("ridge line " + std::to_string(l) + ": points size is not a multiple of 3");
    const std::size_t segs = ridge_segment_count(line);
    if (segs == 0) continue;
    // Start a closed line at a type change, so that no run is cut by the wrap around.
    std::size_t start = 0;
    if (line.closed)
      for (std::size_t s = 0; s < segs; ++s)
        if (ridge_segment_type(line, s) != ridge_segment_type(line, (s + segs - 1) % segs)) {
          start = s;
          break;
        }
    std::size_t s = 0;
    while (s < segs) {
      const RidgeType t = ridge_segment_type(line, (start + s) % segs);
      std::size_t e = s + 1;
      while (e < segs && ridge_segment_type(line, (start + e) % segs) == t) ++e;
      runs.push_back({l, start + s, e - s + 1, t});
      s = e;
    }
  }
  return runs;
}

RidgeFormat ridge_format_of(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (e == ".vtk") return RidgeFormat::vtk;
  if (e == ".obj") return RidgeFormat::obj;
  if (e == ".ply") return RidgeFormat::ply;
  throw std::invalid_argument(path + ": ridge output must end in .vtk, .obj or .ply");
}

namespace {

// ---------------------------------------------------------------- formatting

using io_detail::append_integer;
using io_detail::append_number;


void put_short(std::string& out, double v) { io_detail::append_short(out, v); }  // colours, comments

template <class T>
void put_binary(std::string& out, T value, std::endian order) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (order != std::endian::native) std::reverse(bytes, bytes + sizeof(T));
  out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

// The points every format writes: each run's points in order, then the umbilics.
// A closed run that goes all the way round ends on its own first point.
struct Layout {
  std::vector<RidgeRun> runs;
  std::vector<std::size_t> run_end;         // one past the last output point of each run
  std::vector<index_t> ids;                 // output point ids along the runs, run after run
  std::vector<std::size_t> ids_end;         // run k's ids are ids[ids_end[k-1] .. ids_end[k])
  std::vector<std::array<double, 3>> points;
  std::vector<int> point_class;             // ridge class, -1 for umbilics
  std::size_t ridge_points = 0;             // umbilics follow
  std::size_t segments = 0;
  std::span<const index_t> run_ids(std::size_t k) const {
    const std::size_t b = k ? ids_end[k - 1] : 0;
    return {ids.data() + b, ids_end[k] - b};
  }
};

void check_report(const RidgeReport& r) {
  for (std::size_t l = 0; l < r.lines.size(); ++l)
    for (index_t u : r.lines[l].umbilics)
      if (u < -1 || u >= static_cast<index_t>(r.umbilics.size()))
        throw std::invalid_argument("ridge line " + std::to_string(l) + ": umbilic " + std::to_string(u) +
                                    " out of range");
}

Layout layout(const RidgeReport& r) {
  check_report(r);
  Layout out;
  out.runs = ridge_runs(r);
  std::size_t total = r.umbilics.size();
  for (const RidgeRun& run : out.runs) total += run.count;
  out.ids.reserve(total);
  out.points.reserve(total);
  out.point_class.reserve(total);
  out.ids_end.reserve(out.runs.size());
  out.run_end.reserve(out.runs.size());
  for (std::size_t k = 0; k < out.runs.size(); ++k) {
    const RidgeRun& run = out.runs[k];
    const RidgeLine& line = r.lines[run.line];
    // Points of a closed line are taken modulo its segments (a repeated last point is the first).
    const std::size_t n = line.closed ? ridge_segment_count(line) : line.num_points();
    const int cls = ridge_class(line.color, run.type);
    const index_t base = static_cast<index_t>(out.points.size());
    for (std::size_t i = 0; i < run.count; ++i) {
      const std::size_t p = (run.first + i) % n;
      if (i + 1 == run.count && i > 0 && p == run.first % n) {
        out.ids.push_back(base);  // all the way round
        continue;
      }
      out.ids.push_back(static_cast<index_t>(out.points.size()));
      out.points.push_back({line.points[3 * p], line.points[3 * p + 1], line.points[3 * p + 2]});
      out.point_class.push_back(cls);
    }
    out.ids_end.push_back(out.ids.size());
    out.segments += run.count - 1;
    out.run_end.push_back(out.points.size());
  }
  out.ridge_points = out.points.size();
  for (const Umbilic& u : r.umbilics) {
    out.points.push_back(u.position);
    out.point_class.push_back(-1);
  }
  return out;
}

using io_detail::ChunkedWriter;

std::string summary_comment(const RidgeReport& r, std::size_t runs, std::size_t segments) {
  return "jetridge ridges: " + std::to_string(r.lines.size()) + " ridge lines (" + std::to_string(runs) +
         " runs of one type, " + std::to_string(segments) + " segments), " + std::to_string(r.umbilics.size()) +
         " umbilics";
}
std::string summary_comment(const RidgeReport& r, const Layout& lay) { return summary_comment(r, lay.runs.size(), lay.segments); }

}  // namespace

// ---------------------------------------------------------------- VTK

void write_ridges_vtk(const std::string& path, const RidgeReport& r, bool binary) {
  const Layout lay = layout(r);
  constexpr auto big = std::endian::big;
  ChunkedWriter sink(path);
  std::string& b = sink.buffer();
  b = "# vtk DataFile Version 3.0\n" + summary_comment(r, lay) + "\n";
  b += binary ? "BINARY\n" : "ASCII\n";
  b += "DATASET POLYDATA\n";
  b += "POINTS " + std::to_string(lay.points.size()) + " double\n";
  for (const auto& p : lay.points) {
    for (int k = 0; k < 3; ++k) {
      if (binary) {
        put_binary(b, p[k], big);
      } else {
        if (k) b += ' ';
        append_number(b, p[k]);
      }
    }
    if (!binary) b += '\n';
    sink.maybe_flush();
  }
  if (binary) b += '\n';
  const std::size_t nu = r.umbilics.size(), nr = lay.runs.size();
  auto put_index = [&](long long v, bool last) {
    if (binary) {
      put_binary(b, static_cast<std::int32_t>(v), big);
    } else {
      append_integer(b, v);
      b += last ? '\n' : ' ';
    }
  };
  if (nu > 0) {
    b += "VERTICES " + std::to_string(nu) + " " + std::to_string(2 * nu) + "\n";
    for (std::size_t u = 0; u < nu; ++u) {
      put_index(1, false);
      put_index(static_cast<long long>(lay.ridge_points + u), true);
    }
    if (binary) b += '\n';
  }
  if (nr > 0) {
    std::size_t size = 0;
    for (std::size_t k = 0; k < nr; ++k) size += 1 + lay.run_ids(k).size();
    b += "LINES " + std::to_string(nr) + " " + std::to_string(size) + "\n";
    for (std::size_t k = 0; k < nr; ++k) {
      const auto ids = lay.run_ids(k);
      put_index(static_cast<long long>(ids.size()), false);
      for (std::size_t i = 0; i < ids.size(); ++i) put_index(ids[i], i + 1 == ids.size());
      sink.maybe_flush();
    }
    if (binary) b += '\n';
  }
  const std::size_t cells = nu + nr;
  if (cells > 0) {
    // Per cell: umbilics first (VTK orders cell data vertices, lines, polygons, strips).
    struct Cell {
      Rgb8 rgb;
      int cls, color, type, line_type, line_id, umbilic_id, umbilic_kind;
      double length, strength, sharpness, umbilic_index;
    };
    std::vector<Cell> c;
    c.reserve(cells);
    for (std::size_t u = 0; u < nu; ++u) {
      const Umbilic& um = r.umbilics[u];
      c.push_back({umbilic_rgb(um.kind), -1, -1, -1, -1, -1, static_cast<int>(u), static_cast<int>(um.kind), 0, 0, 0,
                   um.index});
    }
    for (const RidgeRun& run : lay.runs) {
      const RidgeLine& line = r.lines[run.line];
      const int cls = ridge_class(line.color, run.type);
      c.push_back({ridge_class_rgb(cls), cls, static_cast<int>(line.color), static_cast<int>(run.type),
                   static_cast<int>(line.type), static_cast<int>(run.line), -1, -1, line.length, line.strength,
                   line.sharpness, 0});
    }
    b += "CELL_DATA " + std::to_string(cells) + "\n";
    b += "COLOR_SCALARS rgb 3\n";
    for (const Cell& x : c) {
      for (int k = 0; k < 3; ++k) {
        if (binary) {
          b += static_cast<char>(x.rgb[k]);
        } else {
          if (k) b += ' ';
          put_short(b, x.rgb[k] / 255.0);
        }
      }
      if (!binary) b += '\n';
    }
    if (binary) b += '\n';
    b += "FIELD ridge_data 11\n";
    auto int_array = [&](const char* name, auto get) {
      b += std::string(name) + " 1 " + std::to_string(cells) + " int\n";
      for (std::size_t i = 0; i < cells; ++i) put_index(get(c[i]), i + 1 == cells || i % 16 == 15);
      if (binary) b += '\n';
    };
    auto double_array = [&](const char* name, auto get) {
      b += std::string(name) + " 1 " + std::to_string(cells) + " double\n";
      for (std::size_t i = 0; i < cells; ++i) {
        if (binary) {
          put_binary(b, static_cast<double>(get(c[i])), big);
        } else {
          append_number(b, get(c[i]));
          b += i + 1 == cells || i % 8 == 7 ? '\n' : ' ';
        }
      }
      if (binary) b += '\n';
    };
    int_array("class", [](const Cell& x) { return x.cls; });
    int_array("color", [](const Cell& x) { return x.color; });
    int_array("type", [](const Cell& x) { return x.type; });
    int_array("line_type", [](const Cell& x) { return x.line_type; });
    int_array("line_id", [](const Cell& x) { return x.line_id; });
    int_array("umbilic_id", [](const Cell& x) { return x.umbilic_id; });
    int_array("umbilic_kind", [](const Cell& x) { return x.umbilic_kind; });
    double_array("length", [](const Cell& x) { return x.length; });
    double_array("strength", [](const Cell& x) { return x.strength; });
    double_array("sharpness", [](const Cell& x) { return x.sharpness; });
    double_array("umbilic_index", [](const Cell& x) { return x.umbilic_index; });
  }
  sink.commit();
}

// ---------------------------------------------------------------- OBJ

void write_ridges_obj(const std::string& path, const RidgeReport& r) {
  // Written straight from the lines (no Layout copy): points are numbered as they come.
  check_report(r);
  const std::vector<RidgeRun> runs = ridge_runs(r);
  std::size_t segments = 0;
  for (const RidgeRun& run : runs) segments += run.count - 1;
  ChunkedWriter sink(path);
  std::string& b = sink.buffer();
  b = "# " + summary_comment(r, runs.size(), segments) + "\n";
  b += "# colour classes (vertex colours r g b): blue elliptic = blue, blue hyperbolic = green, red elliptic = red, "
       "red hyperbolic = yellow\n";
  b += "# umbilics (points): lemon = orange, monstar = magenta, star = cyan\n";
  // The colour of a vertex as text, made once per colour.
  auto colour_text = [](const Rgb8& rgb) {
    std::string t;
    for (int k = 0; k < 3; ++k) {
      put_short(t, rgb[k] / 255.0);
      t += k < 2 ? ' ' : '\n';
    }
    return t;
  };
  std::string class_colour[4];
  for (int c = 0; c < 4; ++c) class_colour[c] = colour_text(ridge_class_rgb(c));
  // One append per vertex line, the numbers formatted in place. A run starts on the last
  // point of the run before it (in another colour): its text is kept and reused.
  char line_text[192];
  std::size_t coords_len = 0;
  std::pair<std::size_t, std::size_t> coords_of{SIZE_MAX, SIZE_MAX};  // (line, point) of line_text
  auto put_vertex = [&](const std::array<double, 3>& p, std::string_view colour,
                        std::pair<std::size_t, std::size_t> key = {SIZE_MAX, SIZE_MAX}) {
    if (key.first == SIZE_MAX || key != coords_of) {
      char* at = line_text;
      *at++ = 'v';
      for (int k = 0; k < 3; ++k) {
        *at++ = ' ';
        at = io_detail::format_number(at, line_text + 80, p[k]);
      }
      *at++ = ' ';
      coords_len = static_cast<std::size_t>(at - line_text);
      coords_of = key;
    }
    std::memcpy(line_text + coords_len, colour.data(), colour.size());  // colours are short (< 64)
    b.append(line_text, coords_len + colour.size());
  };
  long long next = 1;  // OBJ numbers vertices from 1
  std::vector<long long> ids;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RidgeRun& run = runs[k];
    const RidgeLine& line = r.lines[run.line];
    const int cls = ridge_class(line.color, run.type);
    // A comment per run, with the line's measures on its first run only.
    const bool first_run = k == 0 || runs[k - 1].line != run.line;
    b += "# line ";
    append_integer(b, static_cast<long long>(run.line));
    b += ' ';
    b += ridge_class_name(cls);
    b += ", ";
    append_integer(b, static_cast<long long>(run.count - 1));
    b += " segments";
    if (first_run) {
      b += " (line ";
      b += to_string(line.color);
      b += ' ';
      b += to_string(line.type);
      if (line.closed) b += ", closed";
      if (line.crest) b += ", crest";
      b += ", length ";
      put_short(b, line.length);
      b += ", strength ";
      put_short(b, line.strength);
      b += ", sharpness ";
      put_short(b, line.sharpness);
      b += ')';
    }
    b += '\n';
    // Points of a closed line are taken modulo its segments; a run all the way round ends on its first point.
    const std::size_t n = line.closed ? ridge_segment_count(line) : line.num_points();
    const long long base = next;
    ids.clear();
    for (std::size_t i = 0; i < run.count; ++i) {
      const std::size_t p = (run.first + i) % n;
      if (i + 1 == run.count && i > 0 && p == run.first % n) {
        ids.push_back(base);
        continue;
      }
      ids.push_back(next++);
      put_vertex({line.points[3 * p], line.points[3 * p + 1], line.points[3 * p + 2]}, class_colour[cls],
                 {run.line, p});
    }
    b += 'l';
    for (long long id : ids) {
      b += ' ';
      append_integer(b, id);
    }
    b += '\n';
    sink.maybe_flush();
  }
  for (std::size_t u = 0; u < r.umbilics.size(); ++u) {
    const Umbilic& um = r.umbilics[u];
    b += "# umbilic " + std::to_string(u) + " " + to_string(um.kind) + ", index " + (um.index < 0 ? "-0.5" : "+0.5") +
         ", " + std::to_string(um.ridges) + " ridge" + (um.ridges == 1 ? "" : "s") +
         (um.ridges == 3 ? (um.symmetric ? ", symmetric" : ", unsymmetric") : "") + "\n";
    put_vertex(um.position, colour_text(umbilic_rgb(um.kind)));
    b += "p ";
    append_integer(b, next++);
    b += '\n';
  }
  sink.commit();
}

// ---------------------------------------------------------------- PLY

void write_ridges_ply(const std::string& path, const RidgeReport& r, bool binary) {
  const Layout lay = layout(r);
  constexpr auto little = std::endian::little;
  ChunkedWriter sink(path);
  std::string& b = sink.buffer();
  b = "ply\n";
  b += binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n";
  b += "comment " + summary_comment(r, lay) + "\n";
  b += "comment classes: blue elliptic = blue, blue hyperbolic = green, red elliptic = red, red hyperbolic = yellow\n";
  b += "comment umbilic vertices (umbilic >= 0, last): 0 lemon = orange, 1 monstar = magenta, 2 star = cyan\n";
  b += "element vertex " + std::to_string(lay.points.size()) + "\n";
  b += "property double x\nproperty double y\nproperty double z\n";
  b += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  b += "property char umbilic\nproperty float umbilic_index\n";
  b += "element edge " + std::to_string(lay.segments) + "\n";
  b += "property int vertex1\nproperty int vertex2\n";
  b += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  b += "property int line\nproperty uchar class\nproperty uchar color\nproperty uchar type\n";
  b += "property double strength\nproperty double sharpness\n";
  b += "end_header\n";
  auto put_rgb = [&](const Rgb8& rgb) {
    for (int k = 0; k < 3; ++k) {
      if (binary) {
        b += static_cast<char>(rgb[k]);
      } else {
        b += ' ';
        append_integer(b, rgb[k]);
      }
    }
  };
  for (std::size_t i = 0; i < lay.points.size(); ++i) {
    const bool umb = i >= lay.ridge_points;
    const Umbilic* um = umb ? &r.umbilics[i - lay.ridge_points] : nullptr;
    const Rgb8 rgb = umb ? umbilic_rgb(um->kind) : ridge_class_rgb(lay.point_class[i]);
    const int kind = umb ? static_cast<int>(um->kind) : -1;
    const float index = umb ? static_cast<float>(um->index) : 0.0f;
    if (binary) {
      for (int k = 0; k < 3; ++k) put_binary(b, lay.points[i][k], little);
      put_rgb(rgb);
      b += static_cast<char>(static_cast<signed char>(kind));
      put_binary(b, index, little);
    } else {
      for (int k = 0; k < 3; ++k) {
        if (k) b += ' ';
        append_number(b, lay.points[i][k]);
      }
      put_rgb(rgb);
      b += ' ';
      append_integer(b, kind);
      b += ' ';
      put_short(b, index);
      b += '\n';
    }
    sink.maybe_flush();
  }
  for (std::size_t k = 0; k < lay.runs.size(); ++k) {
    const RidgeRun& run = lay.runs[k];
    const RidgeLine& line = r.lines[run.line];
    const int cls = ridge_class(line.color, run.type);
    const Rgb8 rgb = ridge_class_rgb(cls);
    const auto ids = lay.run_ids(k);
    for (std::size_t i = 0; i + 1 < ids.size(); ++i) {
      if (binary) {
        put_binary(b, static_cast<std::int32_t>(ids[i]), little);
        put_binary(b, static_cast<std::int32_t>(ids[i + 1]), little);
        put_rgb(rgb);
        put_binary(b, static_cast<std::int32_t>(run.line), little);
        b += static_cast<char>(cls);
        b += static_cast<char>(line.color);
        b += static_cast<char>(run.type);
        put_binary(b, line.strength, little);
        put_binary(b, line.sharpness, little);
      } else {
        append_integer(b, ids[i]);
        b += ' ';
        append_integer(b, ids[i + 1]);
        put_rgb(rgb);
        for (long long v : {static_cast<long long>(run.line), static_cast<long long>(cls),
                            static_cast<long long>(line.color), static_cast<long long>(run.type)}) {
          b += ' ';
          append_integer(b, v);
        }
        b += ' ';
        append_number(b, line.strength);
        b += ' ';
        append_number(b, line.sharpness);
        b += '\n';
      }
    }
    sink.maybe_flush();
  }
  sink.commit();
}

void write_ridges(const std::string& path, const RidgeReport& report, const RidgeFileOptions& options) {
  switch (ridge_format_of(path)) {
    case RidgeFormat::vtk: write_ridges_vtk(path, report, options.binary); break;
    case RidgeFormat::obj: write_ridges_obj(path, report); break;
    case RidgeFormat::ply: write_ridges_ply(path, report, options.binary); break;
  }
}

}  // namespace jetridge
