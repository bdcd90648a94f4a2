// The one place OpenMesh's readers are called.
#include "io_detail.hpp"
#include "soup_importer.hpp"

#include <OpenMesh/Core/IO/IOInstances.hh>
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>

#include <unistd.h>

namespace jetridge::io_detail {

namespace {

// OpenMesh's reader modules are global objects with per-read state, and its
// log streams are global too: one read at a time.
std::mutex openmesh_mutex;

// OpenMesh reports problems on omerr/omlog/omout; jetridge reports them as
// one InputError instead, so they are muted for the duration of a read.
class MutedOpenMeshStreams {
 public:
  MutedOpenMeshStreams()
      : err_(::omerr().is_enabled()), log_(::omlog().is_enabled()), out_(::omout().is_enabled()) {
    ::omerr().disable();
    ::omlog().disable();
    ::omout().disable();
  }
  ~MutedOpenMeshStreams() {
    if (err_) ::omerr().enable();
    if (log_) ::omlog().enable();
    if (out_) ::omout().enable();
  }
  MutedOpenMeshStreams(const MutedOpenMeshStreams&) = delete;
  MutedOpenMeshStreams& operator=(const MutedOpenMeshStreams&) = delete;

 private:
  bool err_, log_, out_;
};

// A private copy of cleaned file content. OpenMesh's stream reading is not an
// option: it skips the header sniffing that configures its OFF reader (which
// then reuses the previous file's settings), so the copy is read by name.
class TemporaryCopy {
 public:
  TemporaryCopy(const std::string& text, const std::string& extension) {
    std::string pattern = (std::filesystem::temp_directory_path() / "jetridge-read-XXXXXX.").string() + extension;
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemps(name.data(), static_cast<int>(extension.size() + 1));
    if (fd < 0) throw Problem(std::string("cannot create a temporary copy: ") + std::strerror(errno));
    path_ = name.data();
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n <= 0) {
        ::close(fd);
        ::unlink(path_.c_str());
        throw Problem("cannot write a temporary copy");
      }
      done += static_cast<std::size_t>(n);
    }
    ::close(fd);
  }
  ~TemporaryCopy() { ::unlink(path_.c_str()); }
  TemporaryCopy(const TemporaryCopy&) = delete;
  TemporaryCopy& operator=(const TemporaryCopy&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

PolygonSoup read_with_openmesh(const std::string& path, const std::string& extension,
                               const std::optional<std::string>& text) {
  PolygonSoup soup;
  SoupImporter importer(soup);
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal;
  bool ok = false;
  {
    std::lock_guard lock(openmesh_mutex);
    MutedOpenMeshStreams muted;
    if (text) {
      const TemporaryCopy copy(*text, extension);
      ok = OpenMesh::IO::IOManager().read(copy.path(), importer, options);
    } else {
      ok = OpenMesh::IO::IOManager().read(path, importer, options);
    }
  }
  if (!ok) throw Problem("OpenMesh could not read this ." + extension + " file");
  // Normals count only when the file declared them.
  if (!options.vertex_has_normal()) std::fill(soup.normal_set.begin(), soup.normal_set.end(), 0);
  return soup;
}

}  // namespace jetridge::io_detail
