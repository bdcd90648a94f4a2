// jetridge's large arrays (Monge forms, adjacency, ridge pieces, output blocks) are
// each written once, front to back. In 4 KiB pages every first touch is a page
// fault, and on a virtual machine faults took about 30% of a whole ridge run
// (bunny00: 9.7k faults; with huge pages 2.6k and 0.7x the CPU time; with the
// retaining heap too, armadillo 4.1k -> 0.4-0.8k faults). glibc reads its
// tunables only at process start, hence one re-execution.
#include "huge_pages.hpp"

#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

void reexec_with_huge_pages(char** argv) {
  if (std::getenv("JETRIDGE_HUGE_PAGES")) return;  // done already, or the user decided
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string t = tunables ? tunables : "";
  if (t.find("glibc.malloc.") != std::string::npos) return;
  // Only "madvise" needs asking; "always" gives them anyway, "never" not at all.
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(in, mode);
  if (mode.find("[madvise]") == std::string::npos) return;
  const std::string set = t.empty() ? std::string(kMallocTunables) : t + ":" + kMallocTunables;
  if (setenv("GLIBC_TUNABLES", set.c_str(), 1) != 0 || setenv("JETRIDGE_HUGE_PAGES", "1", 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: exec failed; run as we are.
  if (tunables) setenv("GLIBC_TUNABLES", tunables, 1);
  else unsetenv("GLIBC_TUNABLES");
}
