#pragma once
// Transparent huge pages for the heap. Opening or importing a large drawing touches hundreds of
// megabytes of fresh memory, and each first touch of a 4 KiB page is a page fault: about 13 µs on
// the project's virtual machine, a second for 100,000 small curves (docs/performance.md). Where
// the kernel gives huge pages to memory that asks for them ("madvise", Debian's default), glibc
// asks for them when its tunable glibc.malloc.hugetlb is 1, which it reads only as the process
// starts. So the program starts itself once more with the tunable set, unless the user set glibc
// tunables of their own; the re-started program removes the variables again, so that what it
// starts (a browser for help, a save worker) starts as usual. Any GLIBC_TUNABLES turns it off
// (under valgrind, whose child the restarted program would not be). Plain C++ and POSIX, no Qt:
// it runs before anything else.

#include <string_view>

namespace curves::app {

inline constexpr const char* tunablesVariable = "GLIBC_TUNABLES";
inline constexpr const char* hugePageTunable = "glibc.malloc.hugetlb=1";
inline constexpr const char* restartedVariable = "CURVEDESIGNER_HUGE_PAGE_HEAP";  // set for the restart only

// Whether to restart with the tunable, given the environment's values (null: unset) and the
// kernel's setting as /sys/kernel/mm/transparent_hugepage/enabled reads ("always [madvise] never").
[[nodiscard]] bool shouldRestartForHugePages(const char* tunables, const char* restarted, std::string_view kernelSetting);

enum class HeapStart { AsStarted, Restarted };  // Restarted: this is the program started again

// First thing in main(): restarts the program with the tunable when shouldRestartForHugePages()
// says so (and carries on as it is if the restart fails); after the restart, removes both
// variables from the environment and says so.
HeapStart startWithHugePageHeap(char* argv[]);

}  // namespace curves::app
