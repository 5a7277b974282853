#include "io/chunked_text.h"

namespace curves::io {

ChunkedText::ChunkedText(Sink sink, std::size_t chunkBytes) : m_sink(std::move(sink)), m_chunkBytes(chunkBytes)
{
    m_buffer.reserve(chunkBytes + 4096);
}

bool ChunkedText::flush()
{
    if (!m_failed && !m_buffer.empty())
        m_failed = !m_sink(m_buffer);
    m_passed += m_buffer.size();
    m_buffer.clear();
    return !m_failed;
}

QByteArray collectText(const std::function<void(ChunkedText&)>& produce)
{
    QByteArray text;
    ChunkedText out([&text](std::string_view chunk) {
        text.append(chunk.data(), qsizetype(chunk.size()));
        return true;
    });
    produce(out);
    out.flush();
    return text;
}

}  // namespace curves::io
