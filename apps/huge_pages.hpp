// Transparent huge pages for the CLI's memory (see huge_pages.cpp).
#pragma once

// Re-executes the program once with glibc's malloc told to use transparent huge
// pages, when the kernel offers them on request and nobody chose otherwise
// (JETRIDGE_HUGE_PAGES=0 or a glibc.malloc.hugetlb tunable already set). Returns
// when there is nothing to do or the re-execution failed.
void reexec_with_huge_pages(char** argv);
