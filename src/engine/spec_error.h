#pragma once
// What is wrong with a curve spec, in words a user understands, with the place it is wrong.

#include <string>

namespace curves::engine {

struct SpecError {
    std::string field;    // path inside the curve: "points[4]", "tangents", "tension", "end.slope"
    int index = -1;       // point index the message is about, or -1
    std::string message;  // a sentence: "x must increase (x[3] = 2, x[4] = 2)"

    // "points[4]: x must increase (x[3] = 2, x[4] = 2)", or the bare message without a field.
    [[nodiscard]] std::string describe() const;
    friend bool operator==(const SpecError&, const SpecError&) = default;
};

// A curve whose solution or pieces are not finite.
[[nodiscard]] SpecError overflowError();

// Shortest text that reads back to the same double ("0.1", "2", "1e+300", "nan", "inf").
[[nodiscard]] std::string formatNumber(double value);
// A number for reading rather than for round trips: at most `digits` significant digits, no
// trailing zeros ("3.84648", "12", "1e-07"); labels of the chapter's systems use it.
[[nodiscard]] std::string displayNumber(double value, int digits = 6);

}  // namespace curves::engine
