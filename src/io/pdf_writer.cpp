#include "io/pdf_writer.h"

#include "model/project.h"

#include <QCoreApplication>

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <vector>

namespace curves::io {

namespace {

using engine::Vec3;

constexpr double pointsPerMm = 72.0 / 25.4;

QString tr(const char* text)
{
    return QCoreApplication::translate("PdfWriter", text);
}

// PDF numbers have no exponent: fixed notation, at most three decimals, no trailing zeros.
char* writeFixed(char* out, double v)
{
    // beyond any page; a drawing is finite (checked by the exporters' fuzz targets), and a NaN
    // would still never reach the file as one
    const double scaled = std::isfinite(v) ? std::clamp(std::round(v * 1000.0), -9e17, 9e17) : 0.0;
    long long n = static_cast<long long>(scaled);
    if (n < 0) {
        *out++ = '-';
        n = -n;
    }
    out = std::to_chars(out, out + 24, n / 1000).ptr;
    if (int frac = int(n % 1000)) {
        *out++ = '.';
        *out++ = char('0' + frac / 100);
        frac %= 100;
        if (frac) {
            *out++ = char('0' + frac / 10);
            if (frac % 10)
                *out++ = char('0' + frac % 10);
        }
    }
    return out;
}

// A content stream's text, deflated as it is made and passed on to `out`.
class DeflatedStream {
public:
    explicit DeflatedStream(ChunkedText& out)
        : m_out(out), m_text([this](std::string_view chunk) { return deflate(chunk, Z_NO_FLUSH); })
    {
        m_ok = deflateInit(&m_z, Z_BEST_SPEED) == Z_OK;  // level 1: several times faster than 6, 10% larger
    }
    ~DeflatedStream() { deflateEnd(&m_z); }
    DeflatedStream(const DeflatedStream&) = delete;
    DeflatedStream& operator=(const DeflatedStream&) = delete;

    ChunkedText& text() { return m_text; }
    void number(double v)
    {
        char buffer[32];
        m_text.append(std::string_view(buffer, std::size_t(writeFixed(buffer, v) - buffer)));
    }
    void numbers(double a, double b, std::string_view op)  // "a b op\n"
    {
        char buffer[80];
        char* p = writeFixed(buffer, a);
        *p++ = ' ';
        p = writeFixed(p, b);
        *p++ = ' ';
        p = std::copy(op.begin(), op.end(), p);
        *p++ = '\n';
        m_text.append(std::string_view(buffer, std::size_t(p - buffer)));
    }
    void curveTo(double x1, double y1, double x2, double y2, double x3, double y3)  // "... c\n"
    {
        char buffer[160];
        char* p = buffer;
        for (const double v : {x1, y1, x2, y2, x3, y3}) {
            p = writeFixed(p, v);
            *p++ = ' ';
        }
        *p++ = 'c';
        *p++ = '\n';
        m_text.append(std::string_view(buffer, std::size_t(p - buffer)));
    }
    // Ends the stream; false if zlib failed (the output's own failures are the caller's to see).
    bool finish()
    {
        m_text.flush();
        return deflate({}, Z_FINISH);
    }

private:
    bool deflate(std::string_view in, int flush)
    {
        if (!m_ok)
            return false;
        m_z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
        m_z.avail_in = uInt(in.size());
        int status = Z_OK;
        do {
            m_z.next_out = m_buffer;
            m_z.avail_out = sizeof m_buffer;
            status = ::deflate(&m_z, flush);
            if (status == Z_STREAM_ERROR)
                return m_ok = false;
            m_out.append(std::string_view(reinterpret_cast<const char*>(m_buffer), sizeof m_buffer - m_z.avail_out));
        } while (m_z.avail_out == 0 || (flush == Z_FINISH && status != Z_STREAM_END));
        return true;
    }

    ChunkedText& m_out;
    ChunkedText m_text;
    z_stream m_z{};
    unsigned char m_buffer[1 << 16];
    bool m_ok = false;
};

// A text string as PDF reads any script: UTF-16BE with its byte order mark, in hex.
std::string textString(const QString& s)
{
    static const char hex[] = "0123456789ABCDEF";
    std::string out = "<FEFF";
    for (const QChar c : s) {
        const ushort u = c.unicode();
        for (const int shift : {12, 8, 4, 0})
            out += hex[(u >> shift) & 0xF];
    }
    return out + '>';
}

// Page coordinates (points, y up from the bottom-left corner) of document points.
struct PageMap {
    double scale, dx, dy;
    PageMap(const Drawing& d, const PdfPage& page)
        : scale(page.placement.scale), dx(page.placement.origin.x() - d.minX * scale),
          dy(page.heightPt - page.placement.origin.y() - d.maxY * scale)
    {
    }
    [[nodiscard]] double x(const Vec3& v) const { return v.x() * scale + dx; }
    [[nodiscard]] double y(const Vec3& v) const { return v.y() * scale + dy; }
};

void strokeColour(DeflatedStream& s, const QColor& c)
{
    s.number(c.redF());
    s.text().append(' ');
    s.number(c.greenF());
    s.text().append(' ');
    s.number(c.blueF());
    s.text().append(" RG\n");
}

void curvePath(DeflatedStream& s, const DrawnCurve& c, const PageMap& at)
{
    s.numbers(at.x(c.pieces.front().p0), at.y(c.pieces.front().p0), "m");
    for (const engine::CubicBezier& z : c.pieces)
        s.curveTo(at.x(z.c1), at.y(z.c1), at.x(z.c2), at.y(z.c2), at.x(z.p3), at.y(z.p3));
    s.text().append(c.closed ? "h S\n" : "S\n");
}

// A circle as four cubics (the usual 0.5523 of the radius for the handles).
void circle(DeflatedStream& s, double x, double y, double r)
{
    const double k = 0.5522847498307936 * r;
    s.numbers(x + r, y, "m");
    s.curveTo(x + r, y + k, x + k, y + r, x, y + r);
    s.curveTo(x - k, y + r, x - r, y + k, x - r, y);
    s.curveTo(x - r, y - k, x - k, y - r, x, y - r);
    s.curveTo(x + k, y - r, x + r, y - k, x + r, y);
    s.text().append("b\n");  // close, fill and stroke
}

// The control points layer as paintDrawing draws it: a dashed grey polygon, white markers.
void controlPoints(DeflatedStream& s, const Drawing& d, const PageMap& at)
{
    const double diagonal = std::hypot(d.width(), d.height()) * at.scale;
    const double marker = diagonal * 0.004, width = diagonal * 0.0008;
    bool started = false;
    for (const DrawnCurve& c : d.curves) {
        if (c.controlPoints.empty())
            continue;
        if (!started) {
            s.text().append("0.431 0.431 0.431 RG 1 g\n");  // Qt's (110, 110, 110)
            s.number(width);
            s.text().append(" w\n");
            started = true;
        }
        s.text().append("[");  // Qt's dash line: 4 on, 2 off, in pen widths
        s.number(4 * width);
        s.text().append(" ");
        s.number(2 * width);
        s.text().append("] 0 d\n");
        for (std::size_t k = 0; k < c.controlPoints.size(); ++k)
            s.numbers(at.x(c.controlPoints[k]), at.y(c.controlPoints[k]), k == 0 ? "m" : "l");
        s.text().append("S [] 0 d\n");
        for (const Vec3& p : c.controlPoints)
            circle(s, at.x(p), at.y(p), marker);
    }
}

// The opacities the curves' colours use, by 8-bit alpha, as graphics state names.
std::map<int, std::string> opacities(const Drawing& d)
{
    std::map<int, std::string> names;
    for (const DrawnCurve& c : d.curves)
        if (c.color.alpha() < 255)
            names.emplace(c.color.alpha(), "/A" + std::to_string(c.color.alpha()));
    return names;
}

void append(ChunkedText& out, const std::string& text)
{
    out.append(std::string_view(text));
}

std::string fixed(double v)
{
    char buffer[32];
    return std::string(buffer, writeFixed(buffer, v));
}

}  // namespace

std::variant<PdfPage, Error> pdfPage(const Drawing& d, const ExportOptions& o, const QString& target)
{
    const double unit = model::millimetresPerUnit(d.units);
    QSizeF mm = pageSizeMm(o.page, o.landscape);
    if (o.page == ExportOptions::Page::Drawing)  // the drawing's own size, with the margins around it
        mm = QSizeF(std::max(d.width() * unit, 1.0) + 2 * o.marginMm, std::max(d.height() * unit, 1.0) + 2 * o.marginMm);
    PdfPage page;
    page.widthPt = mm.width() * pointsPerMm;
    page.heightPt = mm.height() * pointsPerMm;
    const double margin = o.marginMm * pointsPerMm;
    const QRectF area(margin, margin, page.widthPt - 2 * margin, page.heightPt - 2 * margin);
    if (!(o.marginMm >= 0) || !(area.width() > 0) || !(area.height() > 0) || !std::isfinite(page.widthPt * page.heightPt))
        return Error{target, QString(), tr("the page does not fit its margins")};
    const bool fit = o.fitToPage && o.page != ExportOptions::Page::Drawing;
    page.placement = placeOnPage(d, area, pointsPerMm, fit);
    return page;
}

void writePdf(const Drawing& d, const PdfPage& page, ChunkedText& out)
{
    std::vector<std::size_t> offsets;  // of objects 1, 2, ...
    auto object = [&](const std::string& text) {
        offsets.push_back(out.size());
        append(out, std::to_string(offsets.size()) + " 0 obj\n" + text + "\nendobj\n");
    };
    out.append("%PDF-1.4\n%\xE2\xE3\xCF\xD3\n");  // the binary comment marks the file as binary for transfers
    object("<< /Type /Catalog /Pages 2 0 R >>");
    object("<< /Type /Pages /Kids [3 0 R] /Count 1 >>");
    const std::map<int, std::string> alpha = opacities(d);
    std::string states;
    for (const auto& [value, name] : alpha)
        states += name + " << /CA " + fixed(value / 255.0) + " >> ";
    object("<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + fixed(page.widthPt) + ' ' + fixed(page.heightPt) +
           "] /Resources << /ExtGState << " + states + ">> >> /Contents 4 0 R >>");

    offsets.push_back(out.size());
    out.append("4 0 obj\n<< /Length 5 0 R /Filter /FlateDecode >>\nstream\n");
    const std::size_t streamStart = out.size();
    {
        DeflatedStream s(out);
        const PageMap at(d, page);
        s.text().append("1 J 1 j\n");  // round caps and joins
        for (const DrawnCurve& c : d.curves) {
            const auto translucent = alpha.find(c.color.alpha());
            if (translucent != alpha.end())  // in a saved graphics state, restored after the curve
                append(s.text(), "q " + translucent->second + " gs\n");
            strokeColour(s, c.color);
            s.number(c.width * at.scale);
            s.text().append(" w\n");
            curvePath(s, c, at);
            if (translucent != alpha.end())
                s.text().append("Q\n");
        }
        controlPoints(s, d, at);
        s.finish();
    }
    const std::size_t streamLength = out.size() - streamStart;
    out.append("\nendstream\nendobj\n");
    object(std::to_string(streamLength));
    QString title = d.title.isEmpty() ? QStringLiteral("Curve Designer drawing") : d.title;
    if (d.view != engine::StandardView::Top)  // say which side the drawing is seen from, as SVG does
        title += QStringLiteral(" (%1 view)").arg(viewDisplayName(d.view));
    object("<< /Title " + textString(title) + " /Creator (Curve Designer) /Producer (Curve Designer) >>");

    const std::size_t xref = out.size();
    append(out, "xref\n0 " + std::to_string(offsets.size() + 1) + "\n0000000000 65535 f \n");
    for (const std::size_t offset : offsets) {
        char entry[24];
        const std::string digits = std::to_string(offset);
        std::fill(entry, entry + 10, '0');
        std::copy(digits.begin(), digits.end(), entry + 10 - digits.size());
        out.append(std::string_view(entry, 10));
        out.append(" 00000 n \n");
    }
    append(out, "trailer\n<< /Size " + std::to_string(offsets.size() + 1) + " /Root 1 0 R /Info 6 0 R >>\nstartxref\n" +
                    std::to_string(xref) + "\n%%EOF\n");
    out.flush();
}

std::variant<QByteArray, Error> pdfDocument(const Drawing& d, const ExportOptions& o, const QString& target)
{
    auto page = pdfPage(d, o, target);
    if (const auto* e = std::get_if<Error>(&page))
        return *e;
    return collectText([&](ChunkedText& out) { writePdf(d, std::get<PdfPage>(page), out); });
}

}  // namespace curves::io
