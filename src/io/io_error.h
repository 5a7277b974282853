#pragma once
// A problem with a file, said the way the user needs it: which file, where in it, what is wrong.
// text() reads "shapes.curves: curves[2].points[14][1]: expected a finite number, got "abc"".

#include <QString>

namespace curves::io {

struct Error {
    QString source;    // the file as the user named it
    QString location;  // "curves[2].points[14][1]", "line 3, column 7", or empty
    QString message;

    [[nodiscard]] QString text() const
    {
        QString t = source;
        if (!location.isEmpty())
            t += (t.isEmpty() ? QString() : QStringLiteral(": ")) + location;
        return t + (t.isEmpty() ? QString() : QStringLiteral(": ")) + message;
    }
};

}  // namespace curves::io
