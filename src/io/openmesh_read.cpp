// The one place OpenMesh's readers are called.
#include "io_detail.hpp"
#include "soup_importer.hpp"

#include <OpenMesh/Core/IO/IOInstances.hh>
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <mutex>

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

}  // namespace

PolygonSoup read_with_openmesh(const std::string& path, const std::string& extension) {
  PolygonSoup soup;
  SoupImporter importer(soup);
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexNormal;
  bool ok = false;
  {
    std::lock_guard lock(openmesh_mutex);
    MutedOpenMeshStreams muted;
    ok = OpenMesh::IO::IOManager().read(path, importer, options);
  }
  if (!ok) throw Problem("OpenMesh could not read this ." + extension + " file");
  // Normals count only when the file declared them.
  if (!options.vertex_has_normal()) std::fill(soup.normal_set.begin(), soup.normal_set.end(), 0);
  return soup;
}

}  // namespace jetridge::io_detail
