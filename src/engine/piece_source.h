#pragma once
// A solved curve's Bézier pieces made a block at a time, for writers of drawings too large to hold
// them all (exporting a million points, docs/performance.md): it keeps what makes any piece again,
// nothing beyond the spec for local kinds, the knot tangents for natural and function splines
// (24 bytes a point instead of 96 a piece), the pieces themselves for the polynomial (a few
// dozen). The pieces are bit for bit those PiecewiseCurve::build() gives.
// It refers to the spec it was made from, which must outlive it unchanged.

#include "engine/bezier.h"
#include "engine/spec_error.h"

#include <algorithm>
#include <span>
#include <variant>
#include <vector>

namespace curves::engine {

class PieceSource;
using PieceSourceResult = std::variant<PieceSource, SpecError>;

class PieceSource {
public:
    PieceSource() = default;  // no pieces

    // Validates and solves as PiecewiseCurve::build() does, with the same errors, and checks that
    // every piece is finite (one pass making them all).
    [[nodiscard]] static PieceSourceResult make(const CurveSpec& spec);

    [[nodiscard]] std::size_t size() const noexcept { return m_count; }
    [[nodiscard]] bool empty() const noexcept { return m_count == 0; }
    [[nodiscard]] bool isExact() const noexcept { return m_exact; }
    [[nodiscard]] double approximationError() const noexcept { return m_approximationError; }

    // Pieces [first, first + count) of the curve, in order, into `out` (replacing what it held).
    void piecesInto(std::size_t first, std::size_t count, std::vector<CubicBezier>& out) const;

    // Calls visit(std::span<const CubicBezier>) for consecutive blocks of at most blockSize
    // pieces, from the first piece to the last.
    template <typename Visit>
    void forEachBlock(Visit&& visit) const
    {
        std::vector<CubicBezier> block;
        for (std::size_t first = 0; first < m_count; first += blockSize) {
            piecesInto(first, std::min(blockSize, m_count - first), block);
            visit(std::span<const CubicBezier>(block));
        }
    }
    static constexpr std::size_t blockSize = 4096;  // 384 KiB: within the second-level cache

private:
    const CurveSpec* m_spec = nullptr;
    std::size_t m_count = 0;
    std::vector<Vec3> m_tangents;        // natural and function kinds
    std::vector<CubicBezier> m_pieces;   // the polynomial kind: every piece
    bool m_exact = true;
    double m_approximationError = 0.0;
};

}  // namespace curves::engine
