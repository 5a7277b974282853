#pragma once
// Numbers as every file this program writes spells them: the shortest decimal that reads back as
// exactly the same double, in fixed notation unless scientific is shorter ("0.1", "2", "1e+12",
// "1e-05"), -0 as 0. The same text QByteArray::number(v, 'g', QLocale::FloatingPointShortest)
// gives (checked on millions of values by tst_number_text), at a fraction of its cost.

#include <cstddef>

namespace curves::io {

inline constexpr std::size_t maxNumberText = 32;  // "-1.2345678901234567e-308" and room to spare

// Writes the text of finite `v` at `out`, which has room for maxNumberText characters, and returns
// the end of what it wrote (no terminator).
char* writeNumber(char* out, double v) noexcept;

}  // namespace curves::io
