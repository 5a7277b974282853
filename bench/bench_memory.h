#pragma once
// Memory figures for the benchmarks' counters (Linux): the resident size now, and what a piece of
// work adds to it, measured in a forked child so that nothing else in the process (earlier cases,
// the allocator's free lists) blurs it; the peak is sampled every 0.2 ms.

#include <cstddef>
#include <functional>

namespace curves::bench {

[[nodiscard]] std::size_t residentBytes();

// What `work` adds to the resident size, in a child process that first returns its free memory to
// the system: at its peak, and when it returns (what it keeps: `work` may leak what it made, the
// child exits). Zeros if fork fails.
struct MemoryUse {
    std::size_t peak = 0, kept = 0;
};
[[nodiscard]] MemoryUse memoryUse(const std::function<void()>& work);

// The peak alone.
[[nodiscard]] inline std::size_t peakExtraBytes(const std::function<void()>& work)
{
    return memoryUse(work).peak;
}

}  // namespace curves::bench
