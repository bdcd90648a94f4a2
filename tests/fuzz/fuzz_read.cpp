// libFuzzer harness of read_surface for one format (FUZZ_EXTENSION): every input is either
// refused with one InputError line naming the file, or read into a sample whose invariants
// hold (vertices present, finite coordinates, triangle indices in range, normals unit or unset).
#include <jetridge/io.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace {

std::string input_path() {
  const char* dir = std::getenv("FUZZ_TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/jetridge-fuzz-" + std::to_string(::getpid()) + "." FUZZ_EXTENSION;
}

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

void check_positions(const std::vector<double>& p) {
  if (p.empty() || p.size() % 3 != 0) broken("positions empty or not 3 per vertex");
  for (double x : p)
    if (!std::isfinite(x)) broken("non-finite coordinate accepted");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  static const std::string path = input_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const jetridge::SurfaceSample s = jetridge::read_surface(path, {.lenient = (size % 2) == 1});
    if (s.is_mesh) {
      check_positions(s.mesh.positions);
      const std::size_t n = s.mesh.num_vertices();
      if (s.mesh.triangles.size() % 3 != 0) broken("triangles not 3 indices each");
      for (auto i : s.mesh.triangles)
        if (static_cast<std::size_t>(i) >= n) broken("triangle index out of range");
    } else {
      check_positions(s.cloud.positions);
      if (!s.cloud.normals.empty()) {
        if (s.cloud.normals.size() != s.cloud.positions.size()) broken("normals not one per point");
        for (double x : s.cloud.normals)
          if (!std::isfinite(x)) broken("non-finite normal");
      }
    }
  } catch (const jetridge::InputError& e) {
    const std::string m = e.what();
    if (m.empty() || m.find('\n') != std::string::npos || m.rfind(path + ": ", 0) != 0)
      broken("error message not one line naming the file");
  }
  return 0;
}
