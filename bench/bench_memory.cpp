#include "bench_memory.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cstdio>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

namespace curves::bench {

std::size_t residentBytes()
{
    long pages = 0, resident = 0;
    if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
            resident = 0;
        std::fclose(f);
    }
    return std::size_t(resident) * std::size_t(sysconf(_SC_PAGESIZE));
}

MemoryUse memoryUse(const std::function<void()>& work)
{
    int channel[2];
    if (pipe(channel) != 0)
        return {};
    const pid_t child = fork();
    if (child < 0)
        return {};
    if (child == 0) {
        malloc_trim(0);  // so that the work's memory is fresh pages, as in a new process
        const std::size_t before = residentBytes();
        // the kernel's high-water mark still holds the size before the trim: sample instead
        std::atomic<bool> done{false};
        std::atomic<std::size_t> highest{before};
        std::thread sampler([&] {
            while (!done.load()) {
                highest.store(std::max(highest.load(), residentBytes()));
                std::this_thread::sleep_for(std::chrono::microseconds(200));
            }
        });
        work();
        done.store(true);
        sampler.join();
        const std::size_t peak = std::max(highest.load(), residentBytes());
        malloc_trim(0);  // what the work freed is not what it keeps
        const std::size_t after = residentBytes();
        const MemoryUse use{peak > before ? peak - before : 0, after > before ? after - before : 0};
        (void)!write(channel[1], &use, sizeof use);
        _exit(0);
    }
    close(channel[1]);
    MemoryUse use;
    if (read(channel[0], &use, sizeof use) != sizeof use)
        use = {};
    close(channel[0]);
    waitpid(child, nullptr, 0);
    return use;
}

}  // namespace curves::bench
