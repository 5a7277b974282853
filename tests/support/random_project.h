#pragma once
// A random document for round-trip tests: two curves of every kind, 2-D or 3-D, awkward names
// (quotes, tabs, emoji, a lone surrogate), coordinates over 24 orders of magnitude, Hobby
// tensions, directions and curls.

#include "engine/bezier_nodes.h"
#include "model/project.h"

#include <cmath>
#include <random>

namespace curves::test {

inline model::Project randomProject(std::mt19937_64& rng, int dimension)
{
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-12, 11);
    auto coordinate = [&] { return u(rng) * std::pow(10.0, exponent(rng)); };
    auto vec = [&] { return engine::Vec3(coordinate(), coordinate(), dimension == 3 ? coordinate() : 0.0); };
    model::Project p;
    p.title = QStringLiteral("Random \"project\" ✓\nsecond line");
    p.units = model::Units(rng() % 3);
    // in any script, emoji (outside the Basic Multilingual Plane) and a lone surrogate included
    const QString names[] = {QStringLiteral("Plain"), QStringLiteral("With \"quotes\" and \\ back\\slash"),
                             QStringLiteral("Ünïcödé → ∂x/∂u"), QStringLiteral("tab\there"), QStringLiteral(""),
                             QStringLiteral("leaf 🍃 葉 ورقة 𝒞"), QString(QChar(0xd83c)) + QStringLiteral(" lone")};
    constexpr int kinds = int(std::size(engine::allCurveKinds));
    for (int i = 0; i < 2 * kinds; ++i) {
        model::CurveData c;
        c.name = names[i % 7];
        c.spec.kind = engine::allCurveKinds[i % kinds];
        c.spec.dimension = engine::isPlanarKind(c.spec.kind) ? 2 : dimension;
        const int dim = c.spec.dimension;
        const int n = 1 + int(rng() % 9);
        for (int k = 0; k < n; ++k) {
            engine::Vec3 v = vec();
            if (dim == 2)
                v.z() = 0;
            c.spec.points.push_back(model::canonical(v));
        }
        if (c.spec.kind == engine::CurveKind::Hermite)
            for (int k = 0; k < n; ++k)
                c.spec.tangents.push_back(model::canonical(dim == 2 ? engine::Vec3(coordinate(), coordinate(), 0) : vec()));
        if (c.spec.kind == engine::CurveKind::Hobby) {  // some points free, some directed; tensions from 3/4 up
            for (int k = 0; k < n; ++k) {
                c.spec.tangents.push_back(rng() % 2 ? engine::Vec3::Zero() : model::canonical(engine::Vec3(coordinate(), coordinate(), 0)));
                c.spec.tensions.push_back(model::canonical(0.75 + std::abs(u(rng)) * 3));
            }
        }
        c.spec.closed = !engine::isGraphKind(c.spec.kind) && rng() % 2;
        if (c.spec.kind == engine::CurveKind::Bezier) {  // node types, in the document's spelling
            for (int a = 0; a < engine::anchorCount(c.spec); ++a)
                c.spec.nodes.push_back(engine::NodeType(rng() % 3));
            engine::fitNodes(c.spec);
        }
        c.spec.parameterization = engine::allParameterizations[rng() % 3];
        c.spec.tension = model::canonical(u(rng));
        if (c.spec.kind == engine::CurveKind::Function) {
            c.spec.start = {engine::EndCondition::Type::Clamped, engine::Vec3::Zero(), coordinate()};
            c.spec.end = {engine::EndCondition::Type::Natural, engine::Vec3::Zero(), coordinate()};
        } else {
            engine::Vec3 d = vec();
            if (dim == 2)
                d.z() = 0;
            c.spec.start = {engine::EndCondition::Type::Clamped, model::canonical(d), 0.0};
        }
        c.spec.start.curl = model::canonical(std::abs(u(rng)) * 5);  // any kind keeps it
        c.spec.end.curl = i % 3 == 0 ? 1.0 : model::canonical(std::abs(u(rng)));
        c.style.color = QColor::fromRgb(int(rng() % 256), int(rng() % 256), int(rng() % 256));
        c.style.width = 0.01 + std::abs(u(rng));
        c.visible = rng() % 2;
        c.locked = rng() % 2;
        p.curves.push_back(c);
    }
    return p;
}

}  // namespace curves::test
