// Jets of a binary PLY mesh larger than memory (out_of_core.hpp): parts of
// consecutive vertices, faces sorted into one temporary file per part, halos
// gathered from the neighbouring parts, rows streamed out in input order.
#include <jetridge/io.hpp>
#include <jetridge/out_of_core.hpp>
#include <jetridge/parts.hpp>

#include "jets/parts_detail.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace jetridge {

std::size_t parse_memory_size(const std::string& text) {
  const std::string what = "--memory " + text + ": expected a size in bytes, or with K, M, G, T (e.g. 4G)";
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument(what);
  }
  double unit = 1;
  if (used < text.size()) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(text[used])));
    unit = c == 'K' ? 1024.0 : c == 'M' ? 1048576.0 : c == 'G' ? 1073741824.0 : c == 'T' ? 1099511627776.0 : 0;
    ++used;
    if (used < text.size() && (text[used] == 'B' || text[used] == 'b')) ++used;
  }
  if (!(unit > 0) || used != text.size() || !std::isfinite(v) || !(v * unit >= 1) || v * unit > 1e18)
    throw std::invalid_argument(what);
  return static_cast<std::size_t>(v * unit);
}

namespace {

// ---------------------------------------------------------------- binary PLY
enum class Scalar : unsigned char { i8, u8, i16, u16, i32, u32, f32, f64 };

int scalar_size(Scalar s) {
  switch (s) {
    case Scalar::i8: case Scalar::u8: return 1;
    case Scalar::i16: case Scalar::u16: return 2;
    case Scalar::i32: case Scalar::u32: case Scalar::f32: return 4;
    default: return 8;
  }
}

bool scalar_of(const std::string& name, Scalar& s) {
  static const std::pair<const char*, Scalar> names[] = {
      {"char", Scalar::i8},    {"int8", Scalar::i8},    {"uchar", Scalar::u8},   {"uint8", Scalar::u8},
      {"short", Scalar::i16},  {"int16", Scalar::i16},  {"ushort", Scalar::u16}, {"uint16", Scalar::u16},
      {"int", Scalar::i32},    {"int32", Scalar::i32},  {"uint", Scalar::u32},   {"uint32", Scalar::u32},
      {"float", Scalar::f32},  {"float32", Scalar::f32}, {"double", Scalar::f64}, {"float64", Scalar::f64}};
  for (const auto& [n, v] : names)
    if (name == n) return s = v, true;
  return false;
}

double read_scalar(const unsigned char* p, Scalar s) {
  switch (s) {
    case Scalar::i8: return static_cast<std::int8_t>(p[0]);
    case Scalar::u8: return p[0];
    case Scalar::i16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case Scalar::u16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case Scalar::i32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case Scalar::u32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    case Scalar::f32: { float v; std::memcpy(&v, p, 4); return v; }
    default: { double v; std::memcpy(&v, p, 8); return v; }
  }
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) { throw InputError(path + ": " + why); }

class PlyFile {
 public:
  explicit PlyFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) refuse(path, std::string("cannot open: ") + std::strerror(errno));
    size_ = static_cast<std::size_t>(::lseek(fd_, 0, SEEK_END));
    parse_header();
  }
  ~PlyFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  std::size_t vertices() const { return nv_; }
  std::size_t polygons() const { return np_; }

  // Positions of vertices [first, first + count) as read_surface gives them (OpenMesh: single precision).
  void positions(std::size_t first, std::size_t count, double* out) {
    buffer_.resize(count * stride_);
    read_at(vertex_offset_ + first * stride_, buffer_.data(), buffer_.size());
    for (std::size_t i = 0; i < count; ++i)
      for (int k = 0; k < 3; ++k)
        out[3 * i + k] = static_cast<float>(read_scalar(buffer_.data() + i * stride_ + xyz_offset_[k], xyz_type_[k]));
  }

  // Every polygon fan-triangulated, in file order: triangle(face number, a, b, c).
  template <class F>
  void for_each_triangle(F&& triangle) {
    std::size_t at = face_offset_, face = 0;
    std::vector<unsigned char> block;
    std::size_t begin = 0, end = 0;  // of the bytes of the file in `block`
    auto need = [&](std::size_t n) -> const unsigned char* {
      if (at + n > end) {
        const std::size_t size = std::max<std::size_t>(std::size_t{1} << 22, n);
        if (at >= size_) refuse(path_, "truncated: " + std::to_string(np_) + " faces promised, " + std::to_string(face) + " found");
        block.resize(std::min(size, size_ - at));
        read_at(at, block.data(), block.size());
        begin = at, end = at + block.size();
        if (at + n > end) refuse(path_, "truncated: " + std::to_string(np_) + " faces promised, " + std::to_string(face) + " found");
      }
      const unsigned char* p = block.data() + (at - begin);
      at += n;
      return p;
    };
    const int cs = scalar_size(count_type_), is = scalar_size(index_type_);
    std::vector<index_t> corners;
    for (; face < np_; ++face) {
      const double n = read_scalar(need(cs), count_type_);
      if (!(n >= 3) || n != std::floor(n) || n > 1e6)
        refuse(path_, "face " + std::to_string(face) + ": " + std::to_string(static_cast<long long>(n)) + " corners (at least 3)");
      const std::size_t k = static_cast<std::size_t>(n);
      const unsigned char* p = need(k * static_cast<std::size_t>(is));
      corners.resize(k);
      for (std::size_t c = 0; c < k; ++c) {
        const double v = read_scalar(p + c * is, index_type_);
        if (!(v >= 0) || v >= static_cast<double>(nv_))
          refuse(path_, "face " + std::to_string(face) + ": vertex index " + std::to_string(static_cast<long long>(v)) +
                            " out of range (" + std::to_string(nv_) + " vertices)");
        corners[c] = static_cast<index_t>(v);
      }
      for (std::size_t c = 1; c + 1 < k; ++c) triangle(corners[0], corners[c], corners[c + 1]);
    }
  }

 private:
  void read_at(std::size_t offset, unsigned char* out, std::size_t n) {
    std::size_t done = 0;
    while (done < n) {
      const ssize_t r = ::pread(fd_, out + done, n - done, static_cast<off_t>(offset + done));
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) refuse(path_, r == 0 ? "truncated" : std::string("read error: ") + std::strerror(errno));
      done += static_cast<std::size_t>(r);
    }
  }

  void parse_header() {
    std::string head(std::min<std::size_t>(size_, 1 << 16), '\0');
    read_at(0, reinterpret_cast<unsigned char*>(head.data()), head.size());
    const std::size_t stop = head.find("end_header");
    if (head.rfind("ply", 0) != 0 || stop == std::string::npos) refuse(path_, "not a PLY file (no ply ... end_header)");
    const std::size_t eol = head.find('\n', stop);
    if (eol == std::string::npos) refuse(path_, "truncated header");
    vertex_offset_ = eol + 1;
    std::vector<std::string> lines;
    for (std::size_t i = 0, j; i < stop; i = j + 1) {
      j = head.find('\n', i);
      std::string l = head.substr(i, j - i);
      if (!l.empty() && l.back() == '\r') l.pop_back();
      lines.push_back(l);
    }
    enum { none, vertex, face, other } element = none;
    bool format = false, seen_vertex = false, seen_face = false;
    std::size_t offset = 0;
    for (const std::string& l : lines) {
      std::vector<std::string> w;
      for (std::size_t i = 0; i < l.size();) {
        while (i < l.size() && std::isspace(static_cast<unsigned char>(l[i]))) ++i;
        std::size_t j = i;
        while (j < l.size() && !std::isspace(static_cast<unsigned char>(l[j]))) ++j;
        if (j > i) w.push_back(l.substr(i, j - i));
        i = j;
      }
      if (w.empty() || w[0] == "comment" || w[0] == "obj_info" || w[0] == "ply") continue;
      if (w[0] == "format") {
        if (w.size() < 2 || w[1] != "binary_little_endian")
          refuse(path_, "out of core reads binary little-endian PLY only (this one is " + (w.size() > 1 ? w[1] : "?") + ")");
        format = true;
      } else if (w[0] == "element" && w.size() == 3) {
        const double n = std::strtod(w[2].c_str(), nullptr);
        if (!(n >= 0) || n > 2e9) refuse(path_, "bad element count " + w[2]);
        if (w[1] == "vertex" && !seen_vertex && !seen_face) element = vertex, nv_ = static_cast<std::size_t>(n), seen_vertex = true;
        else if (w[1] == "face" && seen_vertex && !seen_face) element = face, np_ = static_cast<std::size_t>(n), seen_face = true;
        else if (seen_face) element = other;  // after the faces: not read
        else refuse(path_, "element " + w[1] + " before the faces: not supported out of core");
      } else if (w[0] == "property") {
        if (element == vertex) {
          Scalar s;
          if (w.size() != 3 || !scalar_of(w[1], s)) refuse(path_, "vertex property '" + l + "' not supported out of core");
          for (int k = 0; k < 3; ++k)
            if (w[2] == std::string(1, static_cast<char>('x' + k))) xyz_offset_[k] = offset, xyz_type_[k] = s, has_[k] = true;
          offset += static_cast<std::size_t>(scalar_size(s));
        } else if (element == face) {
          if (w.size() != 5 || w[1] != "list" || !scalar_of(w[2], count_type_) || !scalar_of(w[3], index_type_) ||
              (w[4] != "vertex_indices" && w[4] != "vertex_index") || face_list_)
            refuse(path_, "face property '" + l + "' not supported out of core (one list of vertex indices)");
          face_list_ = true;
        }
      }
    }
    if (!format) refuse(path_, "no format line");
    if (!seen_vertex || nv_ == 0) refuse(path_, "no vertices");
    if (!has_[0] || !has_[1] || !has_[2]) refuse(path_, "the vertices have no x, y, z");
    if (!seen_face || np_ == 0 || !face_list_) refuse(path_, "no faces: out of core reads meshes");
    stride_ = offset;
    face_offset_ = vertex_offset_ + nv_ * stride_;
    if (face_offset_ > size_)
      refuse(path_, "truncated: " + std::to_string(nv_) + " vertices promised, the file ends before them");
  }

  std::string path_;
  int fd_ = -1;
  std::size_t size_ = 0, nv_ = 0, np_ = 0, vertex_offset_ = 0, face_offset_ = 0, stride_ = 0;
  std::size_t xyz_offset_[3] = {0, 0, 0};
  Scalar xyz_type_[3] = {Scalar::f32, Scalar::f32, Scalar::f32};
  bool has_[3] = {false, false, false}, face_list_ = false;
  Scalar count_type_ = Scalar::u8, index_type_ = Scalar::i32;
  std::vector<unsigned char> buffer_;
};

// ---------------------------------------------------------------- faces sorted by part
// Record: face number and corners. A face is in the file of every part owning one of its corners.
using FaceRecord = std::array<index_t, 4>;

class FaceBuckets {
 public:
  FaceBuckets(const std::string& temp_dir, int parts) {
    std::string base = (temp_dir.empty() ? std::filesystem::temp_directory_path() : std::filesystem::path(temp_dir)) /
                       "jetridge-parts-XXXXXX";
    std::vector<char> name(base.begin(), base.end());
    name.push_back('\0');
    if (!::mkdtemp(name.data())) throw std::runtime_error(base + ": cannot create a temporary directory");
    dir_ = name.data();
    files_.resize(static_cast<std::size_t>(parts));
    buffers_.resize(static_cast<std::size_t>(parts));
    // Unlinked as soon as open, and the directory removed: nothing is left on disk
    // whatever ends the process (a signal, a crash), the space freed when it exits.
    for (int p = 0; p < parts; ++p) {
      files_[p] = std::fopen(path(p).c_str(), "w+b");
      if (!files_[p]) {
        const std::string why = path(p) + ": cannot create: " + std::strerror(errno);
        close_all();
        throw std::runtime_error(why);
      }
      ::unlink(path(p).c_str());
    }
    ::rmdir(dir_.c_str());
  }
  ~FaceBuckets() { close_all(); }
  FaceBuckets(const FaceBuckets&) = delete;
  FaceBuckets& operator=(const FaceBuckets&) = delete;
  void add(int part, const FaceRecord& r) {
    auto& b = buffers_[part];
    b.push_back(r);
    if (b.size() >= 4096) flush(part);
  }
  void finish() {
    for (std::size_t p = 0; p < files_.size(); ++p) {
      flush(static_cast<int>(p));
      std::vector<FaceRecord>().swap(buffers_[p]);
      if (std::fflush(files_[p]) != 0) throw std::runtime_error(path(static_cast<int>(p)) + ": write error");
    }
  }
  void read(int part, std::vector<FaceRecord>& out) {
    std::FILE* f = files_[part];
    std::fseek(f, 0, SEEK_END);
    const long bytes = std::ftell(f);
    std::fseek(f, 0, SEEK_SET);
    const std::size_t n = static_cast<std::size_t>(bytes) / sizeof(FaceRecord);
    const std::size_t at = out.size();
    out.resize(at + n);
    if (n && std::fread(out.data() + at, sizeof(FaceRecord), n, f) != n) throw std::runtime_error(path(part) + ": read error");
  }
  std::size_t bytes() const { return bytes_; }

 private:
  void close_all() {
    for (std::FILE*& f : files_)
      if (f) std::fclose(f), f = nullptr;
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string path(int p) const { return dir_ + "/" + std::to_string(p) + ".faces"; }
  void flush(int p) {
    auto& b = buffers_[p];
    if (b.empty()) return;
    if (std::fwrite(b.data(), sizeof(FaceRecord), b.size(), files_[p]) != b.size())
      throw std::runtime_error(path(p) + ": write error (disk full?)");
    bytes_ += b.size() * sizeof(FaceRecord);
    b.clear();
  }
  std::string dir_;
  std::vector<std::FILE*> files_;
  std::vector<std::vector<FaceRecord>> buffers_;
  std::size_t bytes_ = 0;
};

// ---------------------------------------------------------------- regions
// The parts `parts` with every face touching their vertices (numbered in
// increasing global order) and the other corners of those faces.
struct Region {
  std::vector<index_t> vertices;    // local -> global, increasing
  std::vector<index_t> faces;       // local -> global, increasing
  TriMesh mesh;
  std::vector<unsigned char> complete;  // the vertex's part is loaded: every face around it is here
};

struct Layout {
  std::size_t nv = 0, part_size = 1;
  int parts = 1;
  int part_of(index_t v) const { return static_cast<int>(static_cast<std::size_t>(v) / part_size); }
  std::size_t first(int p) const { return static_cast<std::size_t>(p) * part_size; }
  std::size_t count(int p) const { return std::min(nv, first(p) + part_size) - first(p); }
};

Region load_region(PlyFile& ply, FaceBuckets& buckets, const Layout& layout, const std::set<int>& parts) {
  std::vector<FaceRecord> records;
  for (const int p : parts) buckets.read(p, records);
  std::sort(records.begin(), records.end(), [](const FaceRecord& a, const FaceRecord& b) { return a[0] < b[0]; });
  records.erase(std::unique(records.begin(), records.end(), [](const FaceRecord& a, const FaceRecord& b) { return a[0] == b[0]; }),
                records.end());
  Region r;
  std::vector<unsigned char> loaded(static_cast<std::size_t>(layout.parts), 0);
  for (const int p : parts) loaded[static_cast<std::size_t>(p)] = 1;
  // The corners' numbers span a short range when the mesh is numbered locally: mark
  // them in a dense array over it; otherwise sort them.
  index_t lo = std::numeric_limits<index_t>::max(), hi = -1;
  for (const FaceRecord& f : records)
    for (int c = 1; c < 4; ++c) lo = std::min(lo, f[c]), hi = std::max(hi, f[c]);
  for (const int p : parts) {
    lo = std::min(lo, static_cast<index_t>(layout.first(p)));
    hi = std::max(hi, static_cast<index_t>(layout.first(p) + layout.count(p) - 1));
  }
  const std::size_t span = static_cast<std::size_t>(hi - lo) + 1;
  std::vector<index_t> slot;  // dense: global - lo -> local
  if (span <= 8 * (3 * records.size() + 64)) {
    slot.assign(span, -1);
    for (const FaceRecord& f : records)
      for (int c = 1; c < 4; ++c) slot[static_cast<std::size_t>(f[c] - lo)] = 0;
    for (const int p : parts)
      std::fill_n(slot.begin() + static_cast<std::ptrdiff_t>(layout.first(p) - static_cast<std::size_t>(lo)), layout.count(p), 0);
    for (std::size_t i = 0; i < span; ++i)
      if (slot[i] == 0) slot[i] = static_cast<index_t>(r.vertices.size()), r.vertices.push_back(lo + static_cast<index_t>(i));
  } else {
    r.vertices.reserve(3 * records.size() / 2 + 16);
    for (const FaceRecord& f : records) r.vertices.insert(r.vertices.end(), f.begin() + 1, f.end());
    // Isolated vertices of the parts belong to them too.
    for (const int p : parts)
      for (std::size_t v = layout.first(p); v < layout.first(p) + layout.count(p); ++v) r.vertices.push_back(static_cast<index_t>(v));
    std::sort(r.vertices.begin(), r.vertices.end());
    r.vertices.erase(std::unique(r.vertices.begin(), r.vertices.end()), r.vertices.end());
  }
  const std::size_t nl = r.vertices.size();
  r.mesh.positions.resize(3 * nl);
  r.complete.resize(nl);
  for (std::size_t i = 0; i < nl;) {  // runs of consecutive numbers, one read each
    std::size_t j = i + 1;
    while (j < nl && r.vertices[j] == r.vertices[j - 1] + 1) ++j;
    ply.positions(static_cast<std::size_t>(r.vertices[i]), j - i, &r.mesh.positions[3 * i]);
    for (std::size_t k = i; k < j; ++k) r.complete[k] = loaded[static_cast<std::size_t>(layout.part_of(r.vertices[k]))];
    i = j;
  }
  r.faces.resize(records.size());
  r.mesh.triangles.resize(3 * records.size());
  auto local = [&](index_t g) {
    if (!slot.empty()) return slot[static_cast<std::size_t>(g - lo)];
    return static_cast<index_t>(std::lower_bound(r.vertices.begin(), r.vertices.end(), g) - r.vertices.begin());
  };
  for (std::size_t f = 0; f < records.size(); ++f) {
    r.faces[f] = records[f][0];
    for (int c = 0; c < 3; ++c) r.mesh.triangles[3 * f + c] = local(records[f][1 + c]);
  }
  return r;
}

// Bytes a region of this many vertices takes while its part is fitted (measured
// on grids: the region's arrays, the part's copy, adjacency, fitting scratch).
constexpr std::size_t region_bytes_per_vertex = 700;
constexpr std::size_t owned_bytes_per_vertex = 300;  // the Monge forms and rows of the part's own
// The same while a part's umbilics and ridges are traced: its Monge forms, edge
// topology, patches and crossings besides.
constexpr std::size_t ridge_bytes_per_vertex = 1600;

// A region larger than the memory: the halo it measured, to choose smaller parts.
struct RegionTooLarge {
  std::size_t halo;   // vertices of the region not in the part
  std::string what;
};

// Part p of the region with its halo, `depth` rings deep, its vertices' parts all
// loaded: `parts` grows until the rings short of the depth are complete.
struct Piece {
  Region region;
  MeshPart part;
  std::vector<index_t> global;  // part local -> global
};

Piece piece_of(PlyFile& ply, FaceBuckets& buckets, const Layout& layout, int p, int depth, std::set<int>& parts,
               std::size_t memory, int threads, std::size_t bytes_per_vertex = region_bytes_per_vertex) {
  for (;;) {
    Piece pc;
    pc.region = load_region(ply, buckets, layout, parts);
    const std::size_t need = pc.region.vertices.size() * bytes_per_vertex + layout.count(p) * owned_bytes_per_vertex;
    if (need > memory) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "--memory %.3g MB is too small for one part with its halo (a part of %zu vertices with the %zu "
                    "around it needs about %.3g MB)",
                    static_cast<double>(memory) / 1048576.0, layout.count(p),
                    pc.region.vertices.size() - layout.count(p), static_cast<double>(need) / 1048576.0);
      throw RegionTooLarge{pc.region.vertices.size() - layout.count(p), text};
    }
    const Region& r = pc.region;
    const std::size_t nl = r.vertices.size();
    Partition split;
    split.parts = 2;
    split.part_of_vertex.resize(nl);
    for (std::size_t i = 0; i < nl; ++i) split.part_of_vertex[i] = layout.part_of(r.vertices[i]) == p ? 0 : 1;
    const Csr adjacency = vertex_adjacency(r.mesh.triangles, nl, threads);
    const Csr faces = vertex_faces(r.mesh.triangles, nl);
    PartBuilder builder(view(r.mesh), adjacency, faces, split);
    pc.part = builder.build(0, depth);
    std::set<int> missing;
    for (std::size_t i = 0; i < pc.part.vertices.size(); ++i)
      if (pc.part.complete[i] && !r.complete[pc.part.vertices[i]]) missing.insert(layout.part_of(r.vertices[pc.part.vertices[i]]));
    if (missing.empty()) {
      pc.global.resize(pc.part.vertices.size());
      for (std::size_t i = 0; i < pc.global.size(); ++i) pc.global[i] = r.vertices[pc.part.vertices[i]];
      return pc;
    }
    parts.insert(missing.begin(), missing.end());
  }
}

}  // namespace

// ---------------------------------------------------------------- the mesh of the file, by parts
struct OutOfCoreMesh::Impl {
  std::string input;
  OutOfCoreOptions limits;
  PlyFile ply;
  Layout layout;
  std::unique_ptr<FaceBuckets> buckets;
  OutOfCoreStats st;
  FitTally tally;
  int threads = 1;
  double model_size = 0;
  int monge_fd = -1;  // the Monge forms of every vertex, in input order, once estimated (unlinked)
  std::string monge_path;
  std::size_t monge_count = 0;

  Impl(const std::string& in, const OutOfCoreOptions& l) : input(in), limits(l), ply(in) {}
  ~Impl() { close_monge(); }
  void close_monge() {
    if (monge_fd >= 0) ::close(monge_fd);
    monge_fd = -1;
    monge_count = 0;
  }
  void open_monge() {
    close_monge();
    const std::string base = (limits.temp_dir.empty() ? std::filesystem::temp_directory_path()
                                                       : std::filesystem::path(limits.temp_dir)) / "jetridge-monge-XXXXXX";
    std::vector<char> name(base.begin(), base.end());
    name.push_back('\0');
    monge_fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (monge_fd < 0) throw std::runtime_error(base + ": cannot create a temporary file: " + std::strerror(errno));
    monge_path = name.data();
    ::unlink(monge_path.c_str());  // nothing left on disk whatever ends the process
  }

  // Parts of `part_size` vertices, the faces sorted into their files.
  void cut(std::size_t part_size) {
    buckets.reset();
    layout = Layout{};
    layout.nv = ply.vertices();
    layout.part_size = std::max<std::size_t>(1, part_size);
    layout.parts = static_cast<int>((layout.nv + layout.part_size - 1) / layout.part_size);
    if (layout.parts > 4000) {
      layout.parts = 4000;
      layout.part_size = (layout.nv + 3999) / 4000;
    }
    layout.parts = std::max(layout.parts, 1);
    st = OutOfCoreStats{};
    st.vertices = layout.nv;
    st.parts = layout.parts;
    st.part_vertices = layout.part_size;
    buckets = std::make_unique<FaceBuckets>(limits.temp_dir, layout.parts);
    index_t f = 0;
    ply.for_each_triangle([&](index_t a, index_t b, index_t c) {
      if (f == std::numeric_limits<index_t>::max()) refuse(input, "more than 2^31 - 1 triangles");
      const FaceRecord r{f++, a, b, c};
      const int pa = layout.part_of(a), pb = layout.part_of(b), pc = layout.part_of(c);
      buckets->add(pa, r);
      if (pb != pa) buckets->add(pb, r);
      if (pc != pa && pc != pb) buckets->add(pc, r);
    });
    st.faces = static_cast<std::size_t>(f);
    buckets->finish();
    st.temp_bytes = buckets->bytes();
  }

  EstimateOptions attempt(const EstimateOptions& options, ScaleChoice* scale, const OutOfCoreMesh::Rows& rows, bool keep);
};

namespace {
constexpr std::size_t first_part_size(std::size_t memory) { return std::max<std::size_t>(64, memory / region_bytes_per_vertex / 2); }
}  // namespace

OutOfCoreMesh::OutOfCoreMesh(const std::string& input, const OutOfCoreOptions& limits, bool ridges)
    : impl_(std::make_unique<Impl>(input, limits)) {
  // Parts of half what the memory holds at first, as much as a part's ridges hold when
  // they are traced too; smaller when a halo turns out larger.
  impl_->cut(limits.part_vertices > 0 ? limits.part_vertices
                                      : !ridges ? first_part_size(limits.memory)
                                      : std::min(first_part_size(limits.memory),
                                                 std::max<std::size_t>(64, limits.memory / ridge_bytes_per_vertex / 3)));
}

OutOfCoreMesh::~OutOfCoreMesh() = default;

const OutOfCoreStats& OutOfCoreMesh::stats() const { return impl_->st; }
const FitTally& OutOfCoreMesh::fit_tally() const { return impl_->tally; }
std::size_t OutOfCoreMesh::num_vertices() const { return impl_->layout.nv; }
std::size_t OutOfCoreMesh::num_faces() const { return impl_->st.faces; }
int OutOfCoreMesh::parts() const { return impl_->layout.parts; }
int OutOfCoreMesh::part_of(index_t v) const { return impl_->layout.part_of(v); }
double OutOfCoreMesh::model_size() const { return impl_->model_size; }

EstimateOptions OutOfCoreMesh::estimate(const EstimateOptions& options, ScaleChoice* scale, const Rows& rows, bool keep) {
  Impl& m = *impl_;
  const std::size_t budget = m.limits.memory / region_bytes_per_vertex;
  for (int attempt = 0;; ++attempt) {
    try {
      return m.attempt(options, scale, rows, keep);
    } catch (const RegionTooLarge& e) {
      const double room = (static_cast<double>(budget) - static_cast<double>(e.halo)) * 0.8;
      if (attempt >= 3 || room < 64 || room >= static_cast<double>(m.layout.part_size)) throw std::runtime_error(e.what);
      m.cut(static_cast<std::size_t>(room));
    }
  }
}

void OutOfCoreMesh::load(int part, int depth, MeshPart& out, std::vector<MongeForm>& monge) {
  Impl& m = *impl_;
  if (m.monge_count != m.layout.nv) throw std::logic_error("OutOfCoreMesh::load before estimate(..., keep = true)");
  std::set<int> parts{part};
  Piece pc;
  try {
    pc = piece_of(m.ply, *m.buckets, m.layout, part, depth, parts, m.limits.memory, m.threads, ridge_bytes_per_vertex);
  } catch (const RegionTooLarge& e) {
    throw std::runtime_error(e.what);
  }
  m.st.max_depth = std::max(m.st.max_depth, pc.part.depth);
  m.st.largest_region = std::max(m.st.largest_region, pc.region.vertices.size());
  out = std::move(pc.part);
  out.vertices = std::move(pc.global);
  for (index_t& f : out.faces) f = pc.region.faces[static_cast<std::size_t>(f)];
  // The Monge forms of the part's vertices, runs of consecutive numbers read at once.
  const std::size_t nl = out.vertices.size();
  monge.resize(nl);
  for (std::size_t i = 0; i < nl;) {
    std::size_t j = i + 1;
    while (j < nl && out.vertices[j] == out.vertices[j - 1] + 1) ++j;
    const std::size_t bytes = (j - i) * sizeof(MongeForm);
    const off_t at = static_cast<off_t>(static_cast<std::size_t>(out.vertices[i]) * sizeof(MongeForm));
    for (std::size_t done = 0; done < bytes;) {
      const ssize_t r = ::pread(m.monge_fd, reinterpret_cast<char*>(&monge[i]) + done, bytes - done, at + static_cast<off_t>(done));
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) throw std::runtime_error(m.monge_path + ": read error");
      done += static_cast<std::size_t>(r);
    }
    i = j;
  }
}

void OutOfCoreMesh::prepare(int depth) {
  Impl& m = *impl_;
  if (m.limits.part_vertices > 0) return;  // parts of the size asked for
  // A few parts spread over the file with their halo `depth` rings deep: the
  // largest halo tells how large the parts may be.
  const std::size_t budget = m.limits.memory / ridge_bytes_per_vertex;
  for (int attempt = 0;; ++attempt) {
    std::size_t halo = 0;
    std::string what;
    const int probes = std::min(m.layout.parts, 8);
    for (int k = 0; k < probes; ++k) {
      const int p = probes > 1 ? static_cast<int>(static_cast<long>(k) * (m.layout.parts - 1) / (probes - 1)) : 0;
      std::set<int> parts{p};
      try {
        piece_of(m.ply, *m.buckets, m.layout, p, depth, parts, m.limits.memory, m.threads, ridge_bytes_per_vertex);
      } catch (const RegionTooLarge& e) {
        if (e.halo >= halo) halo = e.halo, what = e.what;
      }
    }
    if (what.empty()) return;
    const double room = (static_cast<double>(budget) - static_cast<double>(halo)) * 0.8;
    if (attempt >= 3 || room < 64 || room >= static_cast<double>(m.layout.part_size)) throw std::runtime_error(what);
    m.cut(static_cast<std::size_t>(room));
  }
}

EstimateOptions OutOfCoreMesh::Impl::attempt(const EstimateOptions& options, ScaleChoice* scale_out,
                                             const OutOfCoreMesh::Rows& rows, bool keep) {
  threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  tally = FitTally{};
  st.max_depth = 0;
  st.largest_region = 0;
  FaceBuckets& buckets = *this->buckets;
  // Pass 1, each part alone (its own vertices are complete): the orientation, the
  // mean edge length in the whole mesh's order, isolated vertices, non-manifold edges.
  bool closed = true;
  double volume = 0, edge_sum = 0;
  std::size_t edge_count = 0;
  std::vector<unsigned char> has_edges;  // per vertex of the part
  std::vector<index_t> samples;
  // The scale's samples: those of the automatic scale, or of the noise measured all the
  // same for the warnings (estimate_mesh_at_scale: 400 samples).
  const bool measure_scale = options.automatic_scale || scale_out;
  const std::size_t sample_target =
      !measure_scale ? 0 : static_cast<std::size_t>(std::max(0, options.automatic_scale ? options.scale.samples : 400));
  const std::size_t stride = std::max<std::size_t>(1, layout.nv / std::max<std::size_t>(1, sample_target));
  std::size_t next_sample = stride / 2;
  const double unit = [&] {  // unit_scale of the whole mesh, from the parts' largest coordinate
    double m = 0;
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // the bounding box, as bounding_box_diagonal goes
    std::vector<double> pos;
    for (int p = 0; p < layout.parts; ++p) {
      pos.resize(3 * layout.count(p));
      ply.positions(layout.first(p), layout.count(p), pos.data());
      for (const double x : pos)
        if (std::isfinite(x)) m = std::max(m, std::abs(x));
      if (p == 0 && !pos.empty())
        for (int k = 0; k < 3; ++k) lo[k] = hi[k] = pos[k];
      for (std::size_t i = 0; i + 2 < pos.size(); i += 3)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], pos[i + k]), hi[k] = std::max(hi[k], pos[i + k]);
    }
    model_size = layout.nv == 0 ? 0.0
                                : std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                            (hi[2] - lo[2]) * (hi[2] - lo[2]));
    return m > 0 ? std::ldexp(1.0, -std::ilogb(m)) : 1.0;
  }();
  for (int p = 0; p < layout.parts; ++p) {
    std::set<int> parts{p};
    const Region r = load_region(ply, buckets, layout, parts);
    const std::size_t nl = r.vertices.size();
    const Csr adjacency = vertex_adjacency(r.mesh.triangles, nl, threads);
    std::vector<index_t> faces_at(nl, 0);
    for (const index_t v : r.mesh.triangles) ++faces_at[v];
    const EdgeTopology topo = edge_topology(view(r.mesh));
    for (std::size_t e = 0; e < topo.num_edges(); ++e)
      if (topo.non_manifold[e] && r.complete[topo.edge_vertices[2 * e]] && !limits.lenient)
        refuse(input, "non-manifold edge " + std::to_string(r.vertices[topo.edge_vertices[2 * e]]) + "-" +
                          std::to_string(r.vertices[topo.edge_vertices[2 * e + 1]]) +
                          " (in more than two faces; accepted in lenient mode)");
    for (std::size_t i = 0; i < nl; ++i) {
      if (!r.complete[i]) continue;
      const index_t deg = adjacency.offsets[i + 1] - adjacency.offsets[i];
      if (deg == 0 && !limits.lenient) refuse(input, "vertex " + std::to_string(r.vertices[i]) + " is in no face (isolated; accepted in lenient mode)");
      if (deg > 0 && faces_at[i] < deg) closed = false;
      const double* a = &r.mesh.positions[3 * i];
      for (const index_t w : adjacency.row(static_cast<index_t>(i))) {
        if (static_cast<std::size_t>(w) <= i) continue;
        const double* b = &r.mesh.positions[3 * static_cast<std::size_t>(w)];
        edge_sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        ++edge_count;
      }
      // The automatic scale's samples: evenly over the numbering, isolated ones skipped.
      const std::size_t g = static_cast<std::size_t>(r.vertices[i]);
      if (g == next_sample && samples.size() < sample_target) {
        if (deg > 0) samples.push_back(static_cast<index_t>(g));
        next_sample += stride;
      }
    }
    for (std::size_t f = 0; f < r.faces.size(); ++f) {
      const index_t* t = &r.mesh.triangles[3 * f];
      if (layout.part_of(r.vertices[std::min({t[0], t[1], t[2]})]) != p) continue;  // each face once
      const double* pa = &r.mesh.positions[3 * t[0]];
      const double* pb = &r.mesh.positions[3 * t[1]];
      const double* pc = &r.mesh.positions[3 * t[2]];
      const double a[3] = {unit * pa[0], unit * pa[1], unit * pa[2]}, b[3] = {unit * pb[0], unit * pb[1], unit * pb[2]},
                   c[3] = {unit * pc[0], unit * pc[1], unit * pc[2]};
      volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
  }
  const double mean_edge = edge_count ? edge_sum / static_cast<double>(edge_count) : 0.0;
  EstimateOptions o = options;
  o.parts = 1;
  o.progress = nullptr;
  o.orientation = closed && volume < 0 ? EstimateOptions::Orientation::flipped : EstimateOptions::Orientation::as_faces;

  // The scale, as resolve_scale gives it on the whole mesh.
  ScaleChoice measured;
  if (measure_scale) {
    // Pass 2: the samples' neighbourhoods at the largest radius tried, with every
    // face around their vertices, gathered into one mesh.
    const double largest = [&] {
      double r = 0;
      for (double x = 1.0; x <= o.scale.max_radius * (1 + 1e-9); x *= o.scale.growth) r = x * mean_edge;
      return r;
    }();
    const NeighborhoodRule ball{NeighborhoodRule::Kind::radius, 0, 0, largest};
    std::vector<index_t> kept_faces;  // global
    std::vector<FaceRecord> kept;
    int depth = detail::first_depth(ball, mean_edge);
    for (std::size_t s = 0; s < samples.size();) {
      const int p = layout.part_of(samples[s]);
      std::size_t e = s;
      while (e < samples.size() && layout.part_of(samples[e]) == p) ++e;
      std::set<int> parts{p};
      for (;;) {
        Piece pc = piece_of(ply, buckets, layout, p, depth, parts, limits.memory, threads);
        const Csr adjacency = vertex_adjacency(pc.part.mesh.triangles, pc.part.mesh.num_vertices(), threads);
        const Csr faces = vertex_faces(pc.part.mesh.triangles, pc.part.mesh.num_vertices());
        RingCollector rings(pc.part.mesh.num_vertices());
        std::vector<index_t> nb;
        bool inside = true;
        std::vector<FaceRecord> found;
        for (std::size_t k = s; k < e && inside; ++k) {
          const index_t v = static_cast<index_t>(std::lower_bound(pc.global.begin(), pc.global.end(), samples[k]) - pc.global.begin());
          rings.collect(adjacency, pc.part.mesh.positions, v, ball, nb);
          for (const index_t w : nb) {
            if (!pc.part.complete[w]) {
              inside = false;
              break;
            }
            for (const index_t f : faces.row(w)) {
              const index_t* t = &pc.part.mesh.triangles[3 * static_cast<std::size_t>(f)];
              found.push_back({pc.region.faces[pc.part.faces[f]], pc.global[t[0]], pc.global[t[1]], pc.global[t[2]]});
            }
          }
        }
        if (inside || pc.part.whole) {
          kept.insert(kept.end(), found.begin(), found.end());
          break;
        }
        depth *= 2;
      }
      s = e;
    }
    std::sort(kept.begin(), kept.end(), [](const FaceRecord& a, const FaceRecord& b) { return a[0] < b[0]; });
    kept.erase(std::unique(kept.begin(), kept.end(), [](const FaceRecord& a, const FaceRecord& b) { return a[0] == b[0]; }),
               kept.end());
    std::vector<index_t> verts;
    for (const FaceRecord& f : kept) verts.insert(verts.end(), f.begin() + 1, f.end());
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    TriMesh m;
    m.positions.resize(3 * verts.size());
    for (std::size_t i = 0; i < verts.size(); ++i) ply.positions(static_cast<std::size_t>(verts[i]), 1, &m.positions[3 * i]);
    m.triangles.reserve(3 * kept.size());
    auto local = [&](index_t g) { return static_cast<index_t>(std::lower_bound(verts.begin(), verts.end(), g) - verts.begin()); };
    for (const FaceRecord& f : kept)
      for (int c = 0; c < 3; ++c) m.triangles.push_back(local(f[1 + c]));
    std::vector<index_t> local_samples;
    for (const index_t g : samples) local_samples.push_back(local(g));
    const Csr adjacency = vertex_adjacency(m.triangles, m.num_vertices(), threads);
    ScaleOptions so = o.scale;
    so.threads = options.threads;
    if (!o.automatic_scale) so.samples = 400;
    const ScaleChoice c = choose_scale(view(m), adjacency, o.jet, so, local_samples, samples, mean_edge);
    measured = c;
  }
  if (o.automatic_scale) {
    const ScaleChoice& c = measured;
    o.automatic_scale = false;
    if (c.radius > 0) {
      o.neighborhood = {NeighborhoodRule::Kind::radius, 0, 0, c.radius};
      o.relative_radius = 0;
    }
  } else if (o.relative_radius > 0) {
    o.neighborhood = {NeighborhoodRule::Kind::radius, 0, 0, o.relative_radius * mean_edge};
    o.relative_radius = 0;
  }

  // Pass 3: the jets, part by part, the rows out in input order (and kept for the ridges).
  if (rows.begin) rows.begin();
  close_monge();
  if (keep) open_monge();
  std::size_t monge_at = 0;
  const NeighborhoodRule rule = resolved_neighborhood(o);
  int depth = detail::first_depth(rule, mean_edge);
  std::vector<MongeForm> q;
  std::vector<double> own_positions;
  std::size_t done = 0;
  for (int p = 0; p < layout.parts; ++p) {
    std::set<int> parts{p};
    Piece pc;
    Csr adjacency;
    for (;;) {
      pc = piece_of(ply, buckets, layout, p, depth, parts, limits.memory, threads);
      adjacency = vertex_adjacency(pc.part.mesh.triangles, pc.part.mesh.num_vertices(), threads);
      if (pc.part.whole || detail::neighbourhoods_inside(pc.part, adjacency, o, threads)) break;
      depth *= 2;
    }
    st.max_depth = std::max(st.max_depth, pc.part.depth);
    st.largest_region = std::max(st.largest_region, pc.region.vertices.size());
    q.resize(pc.part.owned.size());
    estimate_mesh(view(pc.part.mesh), adjacency, pc.part.owned, o, q);
    own_positions.resize(3 * q.size());
    for (std::size_t i = 0; i < q.size(); ++i)
      for (int k = 0; k < 3; ++k) own_positions[3 * i + k] = pc.part.mesh.positions[3 * pc.part.owned[i] + k];
    tally.add(q);
    if (rows.append) rows.append(own_positions, q);
    if (keep) {
      const char* bytes = reinterpret_cast<const char*>(q.data());
      const std::size_t n = q.size() * sizeof(MongeForm);
      for (std::size_t w = 0; w < n;) {
        const ssize_t r = ::pwrite(monge_fd, bytes + w, n - w, static_cast<off_t>(monge_at + w));
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) throw std::runtime_error(monge_path + ": write error (disk full?)");
        w += static_cast<std::size_t>(r);
      }
      monge_at += n;
    }
    done += q.size();
    if (options.progress) options.progress(done, layout.nv);
  }
  if (keep) monge_count = layout.nv;
  if (scale_out) *scale_out = measured;
  return o;
}

EstimateOptions curvature_out_of_core(const std::string& input, const std::string& output,
                                      const EstimateOptions& options, const OutOfCoreOptions& limits,
                                      OutOfCoreStats* stats) {
  OutOfCoreMesh mesh(input, limits, false);
  std::unique_ptr<QuantityCsvStream> out;
  OutOfCoreMesh::Rows rows;
  rows.begin = [&] { out = std::make_unique<QuantityCsvStream>(output); };  // again after a new cut
  rows.append = [&](std::span<const double> positions, std::span<const MongeForm> q) { out->append(positions, q); };
  const EstimateOptions used = mesh.estimate(options, nullptr, rows, false);
  out->commit();
  if (stats) *stats = mesh.stats();
  return used;
}

}  // namespace jetridge
