#include "io/pdf_writer.h"

#include "model/project.h"

#include <QCoreApplication>

#include <libdeflate.h>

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

std::string fixed(double v)
{
    char buffer[32];
    return std::string(buffer, writeFixed(buffer, v));
}

// Numbered objects and where each begins in the file, for the cross-reference table.
class Objects {
public:
    explicit Objects(ChunkedText& out) : m_out(out) {}
    [[nodiscard]] int reserve()
    {
        m_offsets.push_back(0);
        return int(m_offsets.size());
    }
    void begin(int number)  // "N 0 obj\n"
    {
        m_offsets[std::size_t(number - 1)] = m_out.size();
        append(std::to_string(number) + " 0 obj\n");
    }
    void write(int number, const std::string& dictionary)
    {
        begin(number);
        append(dictionary);
        append("\nendobj\n");
    }
    void append(std::string_view text) { m_out.append(text); }
    [[nodiscard]] const std::vector<std::size_t>& offsets() const { return m_offsets; }

private:
    ChunkedText& m_out;
    std::vector<std::size_t> m_offsets;
};

// The page's content, made line by line and cut at line ends into streams of about a mebibyte,
// each deflated by libdeflate and written as soon as it is full: PDF reads an array of content
// streams as their concatenation, so nothing larger than one of them is ever held.
class ContentStreams {
public:
    explicit ContentStreams(Objects& objects) : m_objects(objects)
    {
        m_text.reserve(chunkBytes + 4096);
    }
    ~ContentStreams() { libdeflate_free_compressor(m_compressor); }
    ContentStreams(const ContentStreams&) = delete;
    ContentStreams& operator=(const ContentStreams&) = delete;

    void op(std::initializer_list<double> operands, std::string_view name)  // "1 2 m\n"
    {
        const std::size_t at = m_text.size();
        m_text.resize(at + operands.size() * 26 + name.size() + 1);
        char* p = m_text.data() + at;
        for (const double v : operands) {
            p = writeFixed(p, v);
            *p++ = ' ';
        }
        p = std::copy(name.begin(), name.end(), p);
        *p++ = '\n';
        m_text.resize(std::size_t(p - m_text.data()));
        endLine();
    }
    void line(std::string_view text)  // whole lines, each ending in '\n'
    {
        m_text.append(text);
        endLine();
    }
    void finish() { writeStream(); }  // what is left
    // The streams' object numbers, in order.
    [[nodiscard]] const std::vector<int>& streams() const { return m_streams; }

private:
    static constexpr std::size_t chunkBytes = std::size_t(1) << 20;

    void endLine()
    {
        if (m_text.size() >= chunkBytes)
            writeStream();
    }
    void writeStream()
    {
        if (m_text.empty())
            return;
        if (!m_compressor)  // level 1: half of zlib's time at its own fastest, 9% smaller
            m_compressor = libdeflate_alloc_compressor(1);
        m_deflated.resize(m_compressor ? libdeflate_zlib_compress_bound(m_compressor, m_text.size()) : 0);
        const std::size_t length =
            m_compressor ? libdeflate_zlib_compress(m_compressor, m_text.data(), m_text.size(), m_deflated.data(), m_deflated.size()) : 0;
        const int number = m_objects.reserve();
        m_streams.push_back(number);
        m_objects.begin(number);
        if (length > 0) {
            m_objects.append("<< /Length " + std::to_string(length) + " /Filter /FlateDecode >>\nstream\n");
            m_objects.append(std::string_view(m_deflated.data(), length));
        } else {  // no memory for the compressor: the text as it is, still a valid file
            m_objects.append("<< /Length " + std::to_string(m_text.size()) + " >>\nstream\n");
            m_objects.append(m_text);
        }
        m_objects.append("\nendstream\nendobj\n");
        m_text.clear();
    }

    Objects& m_objects;
    std::string m_text;
    std::vector<char> m_deflated;
    libdeflate_compressor* m_compressor = nullptr;
    std::vector<int> m_streams;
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

void curvePath(ContentStreams& s, const DrawnCurve& c, const PageMap& at)
{
    const Vec3 start = c.start();
    s.op({at.x(start), at.y(start)}, "m");
    c.forEachPiece([&](const engine::CubicBezier& z) { s.op({at.x(z.c1), at.y(z.c1), at.x(z.c2), at.y(z.c2), at.x(z.p3), at.y(z.p3)}, "c"); });
    s.line(c.closed ? "h S\n" : "S\n");
}

// A circle as four cubics (the usual 0.5523 of the radius for the handles), filled and stroked.
void circle(ContentStreams& s, double x, double y, double r)
{
    const double k = 0.5522847498307936 * r;
    s.op({x + r, y}, "m");
    s.op({x + r, y + k, x + k, y + r, x, y + r}, "c");
    s.op({x - k, y + r, x - r, y + k, x - r, y}, "c");
    s.op({x - r, y - k, x - k, y - r, x, y - r}, "c");
    s.op({x + k, y - r, x + r, y - k, x + r, y}, "c");
    s.line("b\n");
}

// The control points layer as paintDrawing draws it: a dashed grey polygon, white markers.
void controlPoints(ContentStreams& s, const Drawing& d, const PageMap& at)
{
    const double diagonal = std::hypot(d.width(), d.height()) * at.scale;
    const double marker = diagonal * 0.004, width = diagonal * 0.0008;
    bool started = false;
    for (const DrawnCurve& c : d.curves) {
        if (c.controlPoints.empty())
            continue;
        if (!started) {
            s.line("0.431 0.431 0.431 RG 1 g\n");  // Qt's (110, 110, 110), white markers
            s.op({width}, "w");
            started = true;
        }
        s.line("[" + fixed(4 * width) + ' ' + fixed(2 * width) + "] 0 d\n");  // Qt's dash line: 4 on, 2 off
        for (std::size_t k = 0; k < c.controlPoints.size(); ++k)
            s.op({at.x(c.controlPoints[k]), at.y(c.controlPoints[k])}, k == 0 ? "m" : "l");
        s.line("S [] 0 d\n");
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
    out.append("%PDF-1.4\n%\xE2\xE3\xCF\xD3\n");  // the binary comment marks the file as binary for transfers
    Objects objects(out);
    const int catalog = objects.reserve(), pages = objects.reserve(), pageObject = objects.reserve(), info = objects.reserve();
    objects.write(catalog, "<< /Type /Catalog /Pages " + std::to_string(pages) + " 0 R >>");
    QString title = d.title.isEmpty() ? QStringLiteral("Curve Designer drawing") : d.title;
    if (d.view != engine::StandardView::Top)  // say which side the drawing is seen from, as SVG does
        title += QStringLiteral(" (%1 view)").arg(viewDisplayName(d.view));
    objects.write(info, "<< /Title " + textString(title) + " /Creator (Curve Designer) /Producer (Curve Designer) >>");

    const std::map<int, std::string> alpha = opacities(d);
    ContentStreams s(objects);
    const PageMap at(d, page);
    s.line("1 J 1 j\n");  // round caps and joins
    for (const DrawnCurve& c : d.curves) {
        const auto translucent = alpha.find(c.color.alpha());
        if (translucent != alpha.end())  // in a saved graphics state, restored after the curve
            s.line("q " + translucent->second + " gs\n");
        s.op({c.color.redF(), c.color.greenF(), c.color.blueF()}, "RG");
        s.op({c.width * at.scale}, "w");
        curvePath(s, c, at);
        if (translucent != alpha.end())
            s.line("Q\n");
    }
    controlPoints(s, d, at);
    s.finish();

    std::string states, contents;
    for (const auto& [value, name] : alpha)
        states += name + " << /CA " + fixed(value / 255.0) + " >> ";
    for (const int stream : s.streams())
        contents += std::to_string(stream) + " 0 R ";
    objects.write(pages, "<< /Type /Pages /Kids [" + std::to_string(pageObject) + " 0 R] /Count 1 >>");
    objects.write(pageObject, "<< /Type /Page /Parent " + std::to_string(pages) + " 0 R /MediaBox [0 0 " + fixed(page.widthPt) +
                                  ' ' + fixed(page.heightPt) + "] /Resources << /ExtGState << " + states +
                                  ">> >> /Contents [" + contents + "] >>");

    const std::size_t xref = out.size();
    const std::string count = std::to_string(objects.offsets().size() + 1);
    objects.append("xref\n0 " + count + "\n0000000000 65535 f \n");
    for (const std::size_t offset : objects.offsets()) {
        char entry[24];
        const std::string digits = std::to_string(offset);
        std::fill(entry, entry + 10, '0');
        std::copy(digits.begin(), digits.end(), entry + 10 - digits.size());
        out.append(std::string_view(entry, 10));
        out.append(" 00000 n \n");
    }
    objects.append("trailer\n<< /Size " + count + " /Root " + std::to_string(catalog) + " 0 R /Info " + std::to_string(info) +
                   " 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n");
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
