// Started by tst_huge_page_heap: starts as the program does (app/huge_page_heap.h), then touches
// 64 MiB of heap and prints whether it was restarted, whether the variables are gone and how
// much of its memory the kernel gave as huge pages.

#include "app/huge_page_heap.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

int main(int, char* argv[])
{
    const curves::app::HeapStart start = curves::app::startWithHugePageHeap(argv);
    const std::size_t size = std::size_t(64) << 20;
    auto* block = static_cast<char*>(std::malloc(size));
    if (!block)
        return 1;
    std::memset(block, 1, size);
    long hugeKb = 0;
    std::ifstream rollup("/proc/self/smaps_rollup");
    for (std::string line; std::getline(rollup, line);)
        if (line.rfind("AnonHugePages:", 0) == 0)
            hugeKb = std::atol(line.c_str() + std::strlen("AnonHugePages:"));
    std::printf("restarted=%d tunables=%s marker=%s huge_kb=%ld touched=%d\n", start == curves::app::HeapStart::Restarted ? 1 : 0,
                std::getenv(curves::app::tunablesVariable) ? "set" : "unset",
                std::getenv(curves::app::restartedVariable) ? "set" : "unset", hugeKb, block[size - 1]);
    std::free(block);
    return 0;
}
