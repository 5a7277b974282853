#include "app/huge_page_heap.h"

#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace curves::app {

bool shouldRestartForHugePages(const char* tunables, const char* restarted, std::string_view kernelSetting)
{
    if (restarted || (tunables && *tunables))  // done already, or the user's own tunables
        return false;
    // "always": every large enough region has huge pages already; "never": none to be had
    return kernelSetting.find("[madvise]") != std::string_view::npos;
}

HeapStart startWithHugePageHeap(char* argv[])
{
    if (std::getenv(restartedVariable)) {
        ::unsetenv(tunablesVariable);
        ::unsetenv(restartedVariable);
        return HeapStart::Restarted;
    }
    std::string setting;
    std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), setting);
    if (!shouldRestartForHugePages(std::getenv(tunablesVariable), nullptr, setting))
        return HeapStart::AsStarted;
    ::setenv(tunablesVariable, hugePageTunable, 1);
    ::setenv(restartedVariable, "1", 1);
    ::execv("/proc/self/exe", argv);
    ::unsetenv(tunablesVariable);  // the restart failed: go on without
    ::unsetenv(restartedVariable);
    return HeapStart::AsStarted;
}

}  // namespace curves::app
