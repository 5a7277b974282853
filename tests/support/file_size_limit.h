#pragma once
// A full disk in a test: while this lives, writes past `bytes` fail with EFBIG (RLIMIT_FSIZE,
// which binds root too) instead of raising SIGXFSZ; the old limit and handler come back after.

#include <csignal>
#include <sys/resource.h>

namespace curves::test {

class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes)
    {
        getrlimit(RLIMIT_FSIZE, &m_old);
        m_handler = std::signal(SIGXFSZ, SIG_IGN);
        struct rlimit tight = m_old;
        tight.rlim_cur = bytes;
        m_active = setrlimit(RLIMIT_FSIZE, &tight) == 0;
    }
    ~FileSizeLimit()
    {
        setrlimit(RLIMIT_FSIZE, &m_old);
        std::signal(SIGXFSZ, m_handler);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

    [[nodiscard]] bool isActive() const noexcept { return m_active; }

private:
    struct rlimit m_old {};
    void (*m_handler)(int) = SIG_DFL;
    bool m_active = false;
};

}  // namespace curves::test
