// Preloaded into the program by tst_cli (LD_PRELOAD): fdatasync and fsync fail with EIO, as on a
// dying disk, so the test can see that a save whose data did not reach the disk is reported.

#include <cerrno>

extern "C" int fdatasync(int)
{
    errno = EIO;
    return -1;
}

extern "C" int fsync(int)
{
    errno = EIO;
    return -1;
}
