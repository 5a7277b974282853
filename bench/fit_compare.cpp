// curvedesigner_fit_compare OUT.csv [N]: writes the fitting benchmark's N points (default
// 100,000) to OUT.csv and prints how many control points each of our fits needs for the
// tolerance: the other half of bench/fitpack_compare.py, which runs SciPy's splprep on the file.

#include "engine/fit.h"
#include "fit_outline.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s OUT.csv [N]\n", argv[0]);
        return 2;
    }
    const int n = argc > 2 ? std::atoi(argv[2]) : 100000;
    const auto points = curves::bench::noisyOutline(n);
    FILE* out = std::fopen(argv[1], "w");
    if (!out)
        return 1;
    for (const auto& p : points)
        std::fprintf(out, "%.17g,%.17g\n", p.x(), p.y());
    std::fclose(out);
    curves::engine::FitOptions options;
    options.tolerance = curves::bench::fitTolerance;
    options.closed = true;
    const auto bezier = curves::engine::fitBezier(points, options);
    const auto bspline = curves::engine::fitBSpline(points, options);
    std::printf("tolerance %.6g\n", options.tolerance);
    std::printf("bezier: %zu control points, deviation %.6g\n", bezier.spec.points.size(), bezier.maxDeviation);
    std::printf("bspline: %zu control points, deviation %.6g\n", bspline.spec.points.size(), bspline.maxDeviation);
    return 0;
}
