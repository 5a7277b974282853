// curvedesigner: the designer window, or a headless command (--sample, --export, --help, --version).

#include "app/cli.h"

#include <QCoreApplication>
#include <QFile>

#include <cstdio>

int main(int argc, char* argv[])
{
    QCoreApplication::setApplicationName(QStringLiteral("curvedesigner"));
    QCoreApplication::setApplicationVersion(QStringLiteral(CURVES_VERSION));
    QCoreApplication::setOrganizationName(QStringLiteral("Curve Designer"));
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    QCoreApplication app(argc, argv);
    QFile out, err;
    if (!out.open(stdout, QIODevice::WriteOnly) || !err.open(stderr, QIODevice::WriteOnly))
        return curves::app::InvalidInput;
    return curves::app::runCli(arguments, out, err);
}
