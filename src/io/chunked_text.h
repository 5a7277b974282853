#pragma once
// Text built piece by piece and handed on in chunks of about a mebibyte: a writer of a large file
// reuses one buffer instead of growing a string of the whole document. The sink returns false
// when it could not take a chunk (a full disk); from then on nothing more is passed to it.

#include "io/number_text.h"

#include <QByteArray>

#include <cstring>
#include <functional>
#include <string>
#include <string_view>

namespace curves::io {

class ChunkedText {
public:
    using Sink = std::function<bool(std::string_view chunk)>;
    explicit ChunkedText(Sink sink, std::size_t chunkBytes = std::size_t(1) << 20);
    ChunkedText(const ChunkedText&) = delete;
    ChunkedText& operator=(const ChunkedText&) = delete;

    void append(std::string_view text)
    {
        m_buffer.append(text);
        if (m_buffer.size() >= m_chunkBytes)
            flush();
    }
    void append(char c)
    {
        m_buffer.push_back(c);
        if (m_buffer.size() >= m_chunkBytes)
            flush();
    }
    void appendLine(std::string_view first, std::string_view second)  // "first\nsecond\n", in one go
    {
        const std::size_t at = m_buffer.size();
        m_buffer.resize(at + first.size() + second.size() + 2);
        char* p = m_buffer.data() + at;
        std::memcpy(p, first.data(), first.size());
        p[first.size()] = '\n';
        std::memcpy(p + first.size() + 1, second.data(), second.size());
        p[first.size() + 1 + second.size()] = '\n';
        if (m_buffer.size() >= m_chunkBytes)
            flush();
    }
    void number(double v)  // writeNumber's text
    {
        const std::size_t at = m_buffer.size();
        m_buffer.resize(at + maxNumberText);
        m_buffer.resize(static_cast<std::size_t>(writeNumber(m_buffer.data() + at, v) - m_buffer.data()));
        if (m_buffer.size() >= m_chunkBytes)
            flush();
    }
    // Passes on what is buffered; false if the sink has refused a chunk.
    bool flush();
    [[nodiscard]] bool failed() const noexcept { return m_failed; }
    // Bytes appended so far, passed on or buffered (a PDF's cross-reference table needs offsets).
    [[nodiscard]] std::size_t size() const noexcept { return m_passed + m_buffer.size(); }

private:
    Sink m_sink;
    std::size_t m_chunkBytes;
    std::string m_buffer;
    std::size_t m_passed = 0;
    bool m_failed = false;
};

// The whole text `produce` makes, in memory (for the callers that want bytes, not a file).
[[nodiscard]] QByteArray collectText(const std::function<void(ChunkedText&)>& produce);

}  // namespace curves::io
