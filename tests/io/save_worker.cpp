// Helper process of tst_save_kill: saves version FIRST of the kill-test project once, then waits
// to be killed. Prints "ready" once the project is built (saving begins) and "saved X" after the
// save, so the test can time a save; a kill lands before, during or after it.
//   save_worker PATH POINTS FIRST(A|B)             saves the project file PATH
//   save_worker STORE POINTS FIRST(A|B) recovery   writes the recovery entry in STORE (taking
//                                                  over the one a killed worker left, if any)

#include "kill_test_project.h"

#include "io/project_file.h"
#include "io/project_writer.h"
#include "io/recovery_store.h"

#include <QString>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

int main(int argc, char** argv)
{
    const bool recovery = argc == 5 && std::strcmp(argv[4], "recovery") == 0;
    if ((argc != 4 && !recovery) || (argv[3][0] != 'A' && argv[3][0] != 'B')) {
        std::fprintf(stderr, "usage: save_worker PATH POINTS A|B [recovery]\n");
        return 2;
    }
    using namespace curves;
    const QString path = QString::fromLocal8Bit(argv[1]);
    const int points = std::atoi(argv[2]);
    const model::Project versions[2] = {test::killTestProject(points, 'A'), test::killTestProject(points, 'B')};
    std::unique_ptr<io::RecoverySlot> slot;
    if (recovery) {
        const auto left = io::recoverableEntries(path);
        slot = left.empty() ? io::RecoverySlot::create(path) : io::RecoverySlot::claim(path, left.front().id);
        if (!slot)
            return 1;
    }
    auto save = [&](const model::Project& p) {
        return recovery ? slot->write(io::writeProject(p), {QStringLiteral("/somewhere/big.curves"), QString()})
                        : io::saveProject(path, p);
    };
    const int version = argv[3][0] == 'A' ? 0 : 1;
    std::printf("ready\n");
    std::fflush(stdout);
    if (const auto error = save(versions[version])) {
        std::fprintf(stderr, "%s\n", qPrintable(error->text()));
        return 1;
    }
    std::printf("saved %c\n", argv[3][0]);
    std::fflush(stdout);
    for (;;)
        ::pause();  // until the kill
}
