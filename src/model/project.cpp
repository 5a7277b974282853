#include "model/project.h"

namespace curves::model {

QString unitsName(Units units)
{
    switch (units) {
    case Units::Millimetres: return QStringLiteral("mm");
    case Units::Inches: return QStringLiteral("in");
    case Units::Pixels: return QStringLiteral("px");
    }
    return QStringLiteral("mm");
}

std::optional<Units> unitsFromName(const QString& name)
{
    for (Units u : {Units::Millimetres, Units::Inches, Units::Pixels})
        if (unitsName(u) == name)
            return u;
    return std::nullopt;
}

double millimetresPerUnit(Units units)
{
    switch (units) {
    case Units::Millimetres: return 1.0;
    case Units::Inches: return 25.4;
    case Units::Pixels: return 25.4 / 96.0;
    }
    return 1.0;
}

QColor paletteColor(int index)
{
    static const QColor colors[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                                    QColor(0xff, 0x7f, 0x0e), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                                    QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf)};
    constexpr int count = int(sizeof colors / sizeof colors[0]);
    return colors[((index % count) + count) % count];
}

}  // namespace curves::model
