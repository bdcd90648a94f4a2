// Transparent huge pages and a retaining heap for the CLI's memory (see huge_pages.cpp).
#pragma once

#include <cstdint>
#include <cstdlib>

// glibc's malloc: ask for transparent huge pages; serve blocks up to 32 MiB (the
// largest allowed) from the heap rather than from fresh mappings; grow the heap
// 64 MiB at a time; keep freed memory for reuse instead of returning it.
inline constexpr const char* kMallocTunables =
    "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:glibc.malloc.top_pad=67108864:"
    "glibc.malloc.trim_threshold=268435456";

// Re-executes the program once with kMallocTunables added to GLIBC_TUNABLES, when
// the kernel offers huge pages on request and nobody chose otherwise
// (JETRIDGE_HUGE_PAGES=0, or glibc.malloc tunables already set). Returns when
// there is nothing to do or the re-execution failed.
void reexec_with_huge_pages(char** argv);

// With huge pages on request the kernel backs only the whole 2 MiB-aligned stretches of
// the heap with them, and the heap starts wherever the loader left it: the first blocks,
// up to 2 MiB of them, would sit in 4 KiB pages, each first touch a fault (11-17 us on a
// virtual machine). One block reaching to the next boundary, never touched, puts the
// blocks after it on whole huge pages (fandisk: reading 4.5-7 ms -> 1.4 ms, 420 -> 170
// faults). Call once, early; it costs a few MiB of untouched address space.
inline void align_heap_to_huge_page() {
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  void* probe = std::malloc(1);
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  std::free(probe);
  const std::uintptr_t gap = ((at + huge - 1) & ~(huge - 1)) - at;
  // The next block's header (16 bytes) then lies just below the boundary.
  [[maybe_unused]] static void* volatile pad;
  if (gap > 65536) pad = std::malloc(gap - 8);
}
