#include "io/svg_reader.h"

#include "engine/bezier_nodes.h"
#include "io/project_reader.h"
#include "io/svg_shapes.h"
#include "io/svg_values.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QHash>
#include <QXmlStreamReader>

#include <algorithm>
#include <cmath>

namespace curves::io {

namespace {

using engine::Vec3;
using svg::Affine;

QString tr(const char* text)
{
    return QCoreApplication::translate("SvgReader", text);
}

const QString svgNamespace = QStringLiteral("http://www.w3.org/2000/svg");
const QString xlinkNamespace = QStringLiteral("http://www.w3.org/1999/xlink");
const QString inkscapeNamespace = QStringLiteral("http://www.inkscape.org/namespaces/inkscape");
const QString sodipodiNamespace = QStringLiteral("http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd");

constexpr int maxDepth = 256;            // elements inside elements
constexpr int maxUseDepth = 32;          // uses of uses
constexpr int maxNotes = 1000;

struct Node {
    QString name;  // the local name; empty outside the SVG namespace
    QXmlStreamAttributes attributes;
    qint64 line = 0;
    std::vector<int> children;
    QString text;  // a title's
};

struct Tree {
    std::vector<Node> nodes;  // the root first
    QHash<QString, int> ids;
};

std::variant<Tree, Error> parseTree(const QByteArray& data, const QString& source)
{
    if (data.trimmed().isEmpty())
        return Error{source, {}, tr("the file is empty")};
    QXmlStreamReader xml(data);
    Tree tree;
    std::vector<int> open;
    while (!xml.atEnd()) {
        const QXmlStreamReader::TokenType token = xml.readNext();
        if (token == QXmlStreamReader::StartElement) {
            if (open.size() >= maxDepth)
                return Error{source, tr("line %1").arg(xml.lineNumber()), tr("elements nested deeper than %1").arg(maxDepth)};
            const bool svg = xml.namespaceUri() == svgNamespace || xml.namespaceUri().isEmpty();
            const int index = int(tree.nodes.size());
            tree.nodes.push_back({svg ? xml.name().toString() : QString(), xml.attributes(), xml.lineNumber(), {}, {}});
            if (!open.empty())
                tree.nodes[std::size_t(open.back())].children.push_back(index);
            if (const QString id = xml.attributes().value(QLatin1String("id")).toString(); !id.isEmpty() && !tree.ids.contains(id))
                tree.ids.insert(id, index);
            open.push_back(index);
        } else if (token == QXmlStreamReader::EndElement) {
            open.pop_back();
        } else if (token == QXmlStreamReader::Characters && !open.empty()) {
            Node& n = tree.nodes[std::size_t(open.back())];
            if (n.name == QLatin1String("title") && n.text.size() < 16384)
                n.text += xml.text();
        }
    }
    if (xml.hasError())
        return Error{source, tr("line %1, column %2").arg(xml.lineNumber()).arg(xml.columnNumber()), xml.errorString()};
    if (tree.nodes.empty() || tree.nodes.front().name != QLatin1String("svg"))
        return Error{source, {}, tree.nodes.empty() ? tr("no SVG document: the file has no elements")
                                                    : tr("no SVG document: the root element is not <svg>")};
    return tree;
}

QString attribute(const Node& n, const char* name)
{
    return n.attributes.value(QString(), QLatin1StringView(name)).toString();
}

std::optional<std::vector<double>> viewBoxOf(const Node& n)
{
    const QString text = attribute(n, "viewBox");
    if (text.trimmed().isEmpty())
        return std::nullopt;
    auto parsed = parseNumberList(text);
    auto* v = std::get_if<std::vector<double>>(&parsed);
    if (!v || v->size() != 4 || !((*v)[2] > 0) || !((*v)[3] > 0))
        return std::nullopt;
    return std::move(*v);
}

// The map of a viewBox onto a viewport of width × height (preserveAspectRatio, meet by default).
Affine viewBoxMap(const std::vector<double>& box, double width, double height, const QString& preserve)
{
    double sx = width / box[2], sy = height / box[3];
    const QString p = preserve.trimmed();
    if (!p.startsWith(QLatin1String("none"))) {
        sx = sy = p.contains(QLatin1String("slice")) ? std::max(sx, sy) : std::min(sx, sy);
    }
    const auto align = [&](const QLatin1StringView min, const QLatin1StringView max) {
        return p.contains(min) ? 0.0 : p.contains(max) ? 1.0 : 0.5;
    };
    const double ax = p.startsWith(QLatin1String("none")) ? 0.0 : align(QLatin1String("xMin"), QLatin1String("xMax"));
    const double ay = p.startsWith(QLatin1String("none")) ? 0.0 : align(QLatin1String("YMin"), QLatin1String("YMax"));
    return {sx, 0, 0, sy, -box[0] * sx + (width - box[2] * sx) * ax, -box[1] * sy + (height - box[3] * sy) * ay};
}

struct Root {
    Affine toDocument;
    model::Units units;
    double size = 1000.0;  // the drawing's diagonal in user units, for the arcs' tolerance
};

model::Units unitsFor(const QString& unit)
{
    if (unit == QLatin1String("mm") || unit == QLatin1String("cm") || unit == QLatin1String("q"))
        return model::Units::Millimetres;
    if (unit == QLatin1String("in") || unit == QLatin1String("pt") || unit == QLatin1String("pc"))
        return model::Units::Inches;
    return model::Units::Pixels;
}

// User units to the document's: the root's width over its viewBox's (in the width's own unit,
// so 100mm over 100 is exactly 1 mm), y flipped about the user origin.
Root rootOf(const Node& svg, const std::optional<model::Units>& into)
{
    const auto absolute = [&](const char* name) -> std::optional<svg::Length> {
        const auto l = svg::parseLength(attribute(svg, name));
        return l && l->value > 0 && svg::pixelsPerUnit(l->unit) ? l : std::nullopt;
    };
    const auto width = absolute("width"), height = absolute("height");
    Root root;
    root.units = into.value_or(unitsFor(width ? width->unit : height ? height->unit : QString()));
    const QString target = model::unitsName(root.units);
    double sx = svg::unitRatio(QStringLiteral("px"), target), sy = sx;
    if (const auto box = viewBoxOf(svg)) {
        root.size = std::hypot((*box)[2], (*box)[3]);
        if (width || height) {
            const svg::Length& w = width ? *width : *height;
            const svg::Length& h = height ? *height : *width;
            sx = w.value / (*box)[width ? 2 : 3] * svg::unitRatio(w.unit, target);
            sy = h.value / (*box)[height ? 3 : 2] * svg::unitRatio(h.unit, target);
            if (!attribute(svg, "preserveAspectRatio").trimmed().startsWith(QLatin1String("none")))
                sx = sy = std::min(sx, sy);
        }
    } else if (width && height) {
        root.size = std::hypot(width->value * *svg::pixelsPerUnit(width->unit), height->value * *svg::pixelsPerUnit(height->unit));
    }
    root.toDocument = {sx, 0, 0, -sy, 0, 0};
    return root;
}

// Properties as they are inherited: the text specified, resolved where used.
struct Style {
    QString stroke = QStringLiteral("none"), fill = QStringLiteral("black"), strokeWidth = QStringLiteral("1"),
            color = QStringLiteral("black");
    bool displayNone = false;  // here or above: the element is not drawn
    bool visibilityHidden = false;
    bool locked = false;  // Inkscape's sodipodi:insensitive, here or above
};

class Walker {
public:
    Walker(const Tree& tree, const Root& root, const SvgReadOptions& options, const QString& source)
        : m_tree(tree), m_root(root), m_options(options), m_source(source)
    {
    }

    void walkRoot()
    {
        const Node& root = m_tree.nodes.front();
        const Style style = styleOf(root, Style());
        for (const Node& child : children(root))
            if (child.name == QLatin1String("title"))
                m_result.title = child.text.simplified();
        walkChildren(root, transformOf(root).value_or(Affine()), style);
        if (m_arcElements > 0)
            arcsApproximated();
    }
    ImportedDrawing take() { return std::move(m_result); }

    struct Stop {  // a limit reached: nothing is imported
        Error error;
    };

private:

    std::vector<std::reference_wrapper<const Node>> children(const Node& n) const
    {
        std::vector<std::reference_wrapper<const Node>> out;
        for (const int c : n.children)
            out.emplace_back(m_tree.nodes[std::size_t(c)]);
        return out;
    }

    static QString label(const Node& n)
    {
        const QString id = attribute(n, "id");
        return id.isEmpty() ? QStringLiteral("<%1>").arg(n.name) : QStringLiteral("<%1 id=\"%2\">").arg(n.name, id);
    }
    QString where(const Node& n) const { return tr("line %1, %2").arg(n.line).arg(label(n)); }

    void note(ImportNote::Kind kind, const Node& n, const QString& message)
    {
        if (int(m_result.notes.size()) < maxNotes)
            m_result.notes.push_back({kind, where(n), message});
        else if (int(m_result.notes.size()) == maxNotes)
            m_result.notes.push_back({ImportNote::Kind::Skipped, {}, tr("more notes are left out")});
    }
    void arcsApproximated()
    {
        const double tolerance = 1e-9 * m_root.size * std::abs(m_root.toDocument.a);
        m_result.notes.push_back({ImportNote::Kind::Approximated, {},
                                  tr("elliptical arcs drawn as cubic pieces within %1 %2 (circles, ellipses, rounded rects and "
                                     "arcs in paths; elements with arcs: %3)")
                                      .arg(tolerance, 0, 'g', 3).arg(model::unitsName(m_root.units)).arg(m_arcElements)});
    }

    std::optional<Affine> transformOf(const Node& n)
    {
        const QString text = attribute(n, "transform");
        if (text.trimmed().isEmpty())
            return Affine();
        auto t = svg::parseTransform(text);
        if (!t)
            note(ImportNote::Kind::Error, n, tr("transform: cannot read \"%1\"; the element is left out").arg(text.left(80)));
        return t;
    }

    static Style styleOf(const Node& n, const Style& parent)
    {
        Style s = parent;
        const QHash<QString, QString> declared = svg::parseStyle(attribute(n, "style"));
        const auto value = [&](const char* name) -> QString {
            const QString key = QLatin1StringView(name);
            QString v = declared.contains(key) ? declared.value(key) : attribute(n, name).trimmed();
            return v == QLatin1String("inherit") ? QString() : v;
        };
        if (const QString v = value("stroke"); !v.isEmpty())
            s.stroke = v;
        if (const QString v = value("fill"); !v.isEmpty())
            s.fill = v;
        if (const QString v = value("stroke-width"); !v.isEmpty())
            s.strokeWidth = v;
        if (const QString v = value("color"); !v.isEmpty())
            s.color = v;
        if (value("display") == QLatin1String("none"))
            s.displayNone = true;
        if (const QString v = value("visibility"); !v.isEmpty())
            s.visibilityHidden = v == QLatin1String("hidden") || v == QLatin1String("collapse");
        if (n.attributes.value(sodipodiNamespace, QLatin1String("insensitive")) == QLatin1String("true"))
            s.locked = true;
        return s;
    }

    void walkChildren(const Node& n, const Affine& ctm, const Style& style)
    {
        for (const Node& child : children(n))
            walk(child, ctm, style);
    }

    void walk(const Node& n, const Affine& parentCtm, const Style& parentStyle)
    {
        if (n.name.isEmpty())
            return;  // another program's namespace (Inkscape's, RDF metadata)
        if (++m_instances > m_options.instanceLimit)
            throw Stop{{m_source, where(n), tr("the file draws more than %1 elements (counting each use)").arg(m_options.instanceLimit)}};
        const QString& e = n.name;
        static const QStringList silent = {
            QStringLiteral("defs"),   QStringLiteral("symbol"),   QStringLiteral("title"),         QStringLiteral("desc"),
            QStringLiteral("metadata"), QStringLiteral("clipPath"), QStringLiteral("mask"),       QStringLiteral("marker"),
            QStringLiteral("pattern"),  QStringLiteral("linearGradient"), QStringLiteral("radialGradient"),
            QStringLiteral("filter"),   QStringLiteral("script"),   QStringLiteral("view"),          QStringLiteral("cursor"),
            QStringLiteral("animate"),  QStringLiteral("animateTransform"), QStringLiteral("animateMotion"),
            QStringLiteral("set"),      QStringLiteral("stop"),     QStringLiteral("font"),          QStringLiteral("font-face")};
        if (silent.contains(e))
            return;  // draws nothing of its own (a symbol only where it is used)
        if (e == QLatin1String("style")) {
            if (!m_styleSheetNoted)
                note(ImportNote::Kind::Skipped, n, tr("style sheets are not read: colours and widths set there are not imported"));
            m_styleSheetNoted = true;
            return;
        }
        const auto own = transformOf(n);
        if (!own)
            return;
        const Affine ctm = parentCtm * *own;
        const Style style = styleOf(n, parentStyle);
        if (e == QLatin1String("g") || e == QLatin1String("a")) {
            walkChildren(n, ctm, style);
        } else if (e == QLatin1String("switch")) {
            for (const Node& child : children(n))
                if (svg::isShape(child.name) || child.name == QLatin1String("g")) {
                    walk(child, ctm, style);  // the first a reader understands
                    break;
                }
        } else if (e == QLatin1String("svg")) {
            walkChildren(n, ctm * viewportMap(n, n), style);
        } else if (e == QLatin1String("use")) {
            use(n, ctm, style);
        } else if (svg::isShape(e)) {
            shape(n, ctm, style);
        } else if (e == QLatin1String("text") || e == QLatin1String("flowRoot")) {
            note(ImportNote::Kind::Skipped, n, tr("text is not imported (in Inkscape, Path ▸ Object to Path makes it paths)"));
        } else if (e == QLatin1String("image") || e == QLatin1String("foreignObject") || e == QLatin1String("video")) {
            note(ImportNote::Kind::Skipped, n, tr("a <%1> draws no curves and is not imported").arg(e));
        } else {
            note(ImportNote::Kind::Skipped, n, tr("<%1> is not an element the importer knows; it is left out").arg(e));
        }
    }

    // A nested svg's or a used symbol's viewport: x, y, and the viewBox scaled into width × height.
    Affine viewportMap(const Node& viewport, const Node& boxed) const
    {
        const auto number = [&](const char* name) {
            const auto l = svg::parseLength(attribute(viewport, name));
            const auto scale = l ? svg::pixelsPerUnit(l->unit) : std::nullopt;
            return scale ? std::optional<double>(l->value * *scale) : std::nullopt;
        };
        Affine map = svg::translation(number("x").value_or(0.0), number("y").value_or(0.0));
        const auto box = viewBoxOf(boxed);
        const auto w = number("width"), h = number("height");
        if (box && w && h && *w > 0 && *h > 0)
            map = map * viewBoxMap(*box, *w, *h, attribute(boxed, "preserveAspectRatio"));
        return map;
    }

    void use(const Node& n, const Affine& ctm, const Style& style)
    {
        QString href = n.attributes.value(xlinkNamespace, QLatin1String("href")).toString();
        if (href.isEmpty())
            href = attribute(n, "href");
        const int target = href.startsWith(QLatin1Char('#')) ? m_tree.ids.value(href.mid(1), -1) : -1;
        if (target < 0) {
            note(ImportNote::Kind::Error, n, href.isEmpty() ? tr("a use without href") : tr("href \"%1\" names no element in the file").arg(href));
            return;
        }
        if (std::find(m_using.begin(), m_using.end(), target) != m_using.end() || int(m_using.size()) >= maxUseDepth) {
            note(ImportNote::Kind::Error, n, tr("href \"%1\" uses itself (or uses nested deeper than %2)").arg(href).arg(maxUseDepth));
            return;
        }
        const Node& used = m_tree.nodes[std::size_t(target)];
        m_using.push_back(target);
        if (used.name == QLatin1String("symbol")) {
            walkChildren(used, ctm * viewportMap(n, used), styleOf(used, style));
        } else {
            const auto number = [&](const char* name) { return svg::parseLength(attribute(n, name)).value_or(svg::Length{}).value; };
            walk(used, ctm * svg::translation(number("x"), number("y")), style);
        }
        m_using.pop_back();
    }

    QString curveName(const Node& n)
    {
        for (const Node& child : children(n))
            if (child.name == QLatin1String("title") && !child.text.simplified().isEmpty())
                return child.text.simplified();
        if (const QString l = n.attributes.value(inkscapeNamespace, QLatin1String("label")).toString(); !l.isEmpty())
            return l;
        if (const QString id = attribute(n, "id"); !id.isEmpty())
            return id;
        return QStringLiteral("%1 %2").arg(n.name).arg(++m_unnamed[n.name]);
    }

    // The colour and width the curve is drawn with: the stroke's, else the fill's colour.
    model::CurveStyle curveStyle(const Node& n, const Style& s, const Affine& toDocument)
    {
        model::CurveStyle out;
        const auto paint = [&](const QString& text) {
            const auto p = svg::parsePaint(text.compare(QLatin1String("currentColor"), Qt::CaseInsensitive) == 0 ? s.color : text);
            if (!p)
                note(ImportNote::Kind::Skipped, n, tr("cannot read the colour \"%1\"; the default is used").arg(text.left(80)));
            return p.value_or(svg::Paint{svg::Paint::Kind::Other, {}});
        };
        const svg::Paint stroke = paint(s.stroke);
        if (stroke.kind == svg::Paint::Kind::Color) {
            out.color = stroke.color;
            const auto w = svg::parseLength(s.strokeWidth);
            const auto scale = w ? svg::pixelsPerUnit(w->unit) : std::nullopt;
            const double width = scale ? w->value * *scale * toDocument.meanScale() : NAN;
            if (std::isfinite(width) && width > 0)
                out.width = width;
            else
                note(ImportNote::Kind::Skipped, n, tr("cannot read the stroke width \"%1\"; the default is used").arg(s.strokeWidth.left(80)));
        } else if (const svg::Paint fill = paint(s.fill); fill.kind == svg::Paint::Kind::Color) {
            out.color = fill.color;
        }
        return out;
    }

    // Inkscape's node letters for each subpath, when they fit (a closed subpath may have one more).
    static std::vector<std::vector<engine::NodeType>> nodeTypes(const QString& letters, const std::vector<PathSubpath>& subpaths)
    {
        for (const bool extraForClosed : {false, true}) {
            std::vector<std::vector<engine::NodeType>> out;
            qsizetype at = 0;
            bool fits = true;
            for (const PathSubpath& p : subpaths) {
                const qsizetype anchors = qsizetype(p.points.size() / 3 + (p.closed ? 0 : 1));
                const qsizetype count = anchors + (p.closed && extraForClosed ? 1 : 0);
                if (at + count > letters.size()) {
                    fits = false;
                    break;
                }
                std::vector<engine::NodeType> types;
                for (qsizetype i = 0; i < anchors; ++i) {
                    const char c = letters[at + i].toLatin1();
                    const auto t = engine::nodeFromLetter(c == 'a' ? 's' : c);  // auto-smooth stays smooth
                    types.push_back(t.value_or(engine::NodeType::Corner));
                }
                out.push_back(std::move(types));
                at += count;
            }
            if (fits && at == letters.size())
                return out;
        }
        return {};
    }

    void shape(const Node& n, const Affine& ctm, const Style& style)
    {
        const Affine toDocument = m_root.toDocument * ctm;
        const double scale = ctm.meanScale();
        const double tolerance = 1e-9 * m_root.size / (scale > 0 ? scale : 1.0);
        svg::ShapeGeometry geometry = svg::shapeGeometry(n.name, n.attributes, tolerance);
        if (!geometry.error.isEmpty())
            note(ImportNote::Kind::Error, n,
                 geometry.subpaths.empty() ? tr("%1; the element is left out").arg(geometry.error)
                                           : tr("%1; drawn up to there").arg(geometry.error));
        if (geometry.subpaths.empty())
            return;
        if (!(scale > 0) || !std::isfinite(scale)) {
            note(ImportNote::Kind::Error, n, tr("its transform flattens it to a line or a point; the element is left out"));
            return;
        }
        const QString name = curveName(n);
        const model::CurveStyle drawn = curveStyle(n, style, toDocument);
        const auto types = nodeTypes(n.attributes.value(sodipodiNamespace, QLatin1String("nodetypes")).toString(), geometry.subpaths);
        bool arcs = false;
        for (std::size_t k = 0; k < geometry.subpaths.size(); ++k) {
            PathSubpath& p = geometry.subpaths[k];
            arcs = arcs || p.hasArcs;
            for (Vec3& point : p.points) {
                point = toDocument.map(point);
                if (!std::isfinite(point.x()) || !std::isfinite(point.y()) || std::abs(point.x()) > maxCoordinate ||
                    std::abs(point.y()) > maxCoordinate) {
                    note(ImportNote::Kind::Error, n, tr("coordinates beyond ±1e12 after its transforms; the element is left out"));
                    return;
                }
            }
            m_result.pointCount += qint64(p.points.size());
            if (m_result.pointCount > m_options.pointLimit)
                throw Stop{{m_source, where(n), tr("more than the limit of %L1 points").arg(m_options.pointLimit)}};
            model::CurveData c;
            c.name = k == 0 ? name : QStringLiteral("%1 %2").arg(name).arg(k + 1);
            c.spec.kind = engine::CurveKind::Bezier;
            c.spec.closed = p.closed;
            c.spec.points = std::move(p.points);
            c.spec.nodes = types.empty() ? engine::detectedNodes(c.spec) : types[k];
            if (std::all_of(c.spec.nodes.begin(), c.spec.nodes.end(), [](engine::NodeType t) { return t == engine::NodeType::Corner; }))
                c.spec.nodes.clear();  // the file's form for all corners
            c.style = drawn;
            c.visible = !style.displayNone && !style.visibilityHidden;
            c.locked = style.locked;
            m_result.curves.push_back(std::move(c));
        }
        m_arcElements += arcs ? 1 : 0;
    }

    const Tree& m_tree;
    const Root m_root;
    const SvgReadOptions m_options;
    const QString m_source;
    ImportedDrawing m_result;
    std::vector<int> m_using;  // the uses being drawn, against cycles
    qint64 m_instances = 0;
    int m_arcElements = 0;
    bool m_styleSheetNoted = false;
    QHash<QString, int> m_unnamed;
};

}  // namespace

std::variant<ImportedDrawing, Error> readSvg(const QByteArray& data, const QString& source, const SvgReadOptions& options)
{
    auto parsed = parseTree(data, source);
    if (auto* e = std::get_if<Error>(&parsed))
        return std::move(*e);
    const Tree& tree = std::get<Tree>(parsed);
    const Root root = rootOf(tree.nodes.front(), options.units);
    Walker walker(tree, root, options, source);
    try {
        walker.walkRoot();
    } catch (const Walker::Stop& stop) {
        return stop.error;
    }
    ImportedDrawing out = walker.take();
    out.units = root.units;
    if (auto e = keepWithinProjectLimits(out, source))
        return *e;
    return out;
}

std::variant<ImportedDrawing, Error> importSvgFile(const QString& path, const SvgReadOptions& options)
{
    auto bytes = importedBytes(path, maxSvgFileBytes, tr("an SVG file"));
    if (auto* e = std::get_if<Error>(&bytes))
        return std::move(*e);
    return readSvg(std::get<QByteArray>(bytes), QFileInfo(path).fileName(), options);
}

}  // namespace curves::io
