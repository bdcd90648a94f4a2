// Transparent huge pages and a retaining heap for the CLI's memory (see huge_pages.cpp).
#pragma once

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
