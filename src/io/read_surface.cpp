// read_surface: file checks, dispatch by extension, and the InputError wrapper.
#include <jetridge/io.hpp>

#include "io_detail.hpp"
#include "text_scan.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <cstdio>

namespace jetridge {

namespace {

using io_detail::Problem;
namespace fs = std::filesystem;

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_mesh_format(const std::string& ext) { return ext == "off" || ext == "obj" || ext == "ply" || ext == "stl"; }
bool is_cloud_format(const std::string& ext) { return ext == "xyz" || ext == "pts" || ext == "txt"; }

std::string load_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw Problem("no such file");
  if (fs::is_directory(st)) throw Problem("is a directory, not a file");
  // A FIFO or device could block forever or never end.
  if (!fs::is_regular_file(st)) throw Problem("not a regular file");
  const std::string ext = lower_extension(path);
  if (!is_mesh_format(ext) && !is_cloud_format(ext))
    throw Problem((ext.empty() ? std::string("no file extension") : "unknown file extension '." + io_detail::excerpt(ext) + "'") +
                  " (expected .off .obj .ply .stl .xyz .pts .txt)");
  std::FILE* in = std::fopen(path.c_str(), "rb");
  if (!in) throw Problem(std::string("cannot open: ") + std::strerror(errno));
  // In blocks: the size in the directory entry may be stale (a file being written).
  std::string bytes;
  std::size_t got = 0;
  bytes.resize(std::max<std::size_t>(fs::file_size(path, ec) + 1, 1 << 16));
  while (true) {
    got += std::fread(bytes.data() + got, 1, bytes.size() - got, in);
    if (got < bytes.size()) break;
    bytes.resize(2 * bytes.size());
  }
  const bool failed = std::ferror(in);
  std::fclose(in);
  if (failed) throw Problem(std::string("read error: ") + std::strerror(errno));
  bytes.resize(got);
  if (bytes.empty()) throw Problem("empty file");
  return bytes;
}

io_detail::ExpectedCounts check_structure(const std::string& ext, std::string_view bytes) {
  if (ext == "ply") return io_detail::check_ply(bytes);
  if (ext == "obj") return io_detail::check_obj(bytes);
  return io_detail::check_stl(bytes);
}

SurfaceSample read_checked(const std::string& path, const ReadOptions& options) {
  const std::string bytes = load_file(path);
  const std::string ext = lower_extension(path);
  if (is_cloud_format(ext)) {
    SurfaceSample sample;
    sample.cloud = io_detail::parse_xyz(bytes);
    return sample;
  }
  io_detail::ExpectedCounts expected;
  io_detail::PolygonSoup soup;
  if (ext == "off") {
    soup = io_detail::read_off(bytes, expected);
  } else {
    expected = check_structure(ext, bytes);
    soup = io_detail::read_with_openmesh(path, ext);
  }
  return io_detail::build_sample(std::move(soup), expected, options);
}

// The path as it goes into a one-line message: control characters become '?'.
std::string one_line(const std::string& path) {
  std::string out = path;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return out;
}

}  // namespace

SurfaceSample read_surface(const std::string& path, const ReadOptions& options) {
  try {
    return read_checked(path, options);
  } catch (const Problem& p) {
    throw InputError(one_line(path) + ": " + p.what());
  } catch (const std::bad_alloc&) {
    throw InputError(one_line(path) + ": out of memory while reading (element counts too large?)");
  } catch (const std::exception& e) {
    // Anything else thrown underneath (OpenMesh, the standard library), kept to one line.
    throw InputError(one_line(path) + ": cannot read: " + io_detail::excerpt(e.what(), 200));
  }
}

TriMesh read_mesh(const std::string& path, const ReadOptions& options) {
  SurfaceSample sample = read_surface(path, options);
  if (!sample.is_mesh) throw InputError(one_line(path) + ": holds a point cloud (no faces), a mesh is needed");
  return std::move(sample.mesh);
}

}  // namespace jetridge
