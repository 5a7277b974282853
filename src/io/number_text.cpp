#include "io/number_text.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace curves::io {

char* writeNumber(char* out, double v) noexcept
{
    if (v == 0.0) {  // -0 too
        *out = '0';
        return out + 1;
    }
    // below 1e15 the standard's shortest form is Qt's (fixed unless scientific is shorter);
    // above, where fixed has more digits than the shortest, Qt pads them with zeros
    if (std::abs(v) < 1e15)
        return std::to_chars(out, out + maxNumberText, v).ptr;
    // the shortest round-trip digits, from the standard library, laid out as Qt's 'g' does
    char sci[maxNumberText];
    const char* const end = std::to_chars(sci, sci + sizeof sci, v, std::chars_format::scientific).ptr;
    const char* p = sci;
    if (*p == '-')
        *out++ = *p++;
    char digits[20];
    int count = 0;
    const char* e = p;
    for (; *e != 'e'; ++e)
        if (*e != '.')
            digits[count++] = *e;
    int exponent = 0;
    std::from_chars(e + (e[1] == '+' ? 2 : 1), end, exponent);
    const int exponentDigits = (exponent < 0 ? -exponent : exponent) >= 100 ? 3 : 2;
    const int scientificLength = count + (count > 1 ? 1 : 0) + 2 + exponentDigits;
    const int fixedLength = exponent >= 0 ? (count > exponent + 1 ? count + 1 : exponent + 1) : 1 + count - exponent;
    if (fixedLength > scientificLength) {
        const auto n = static_cast<std::size_t>(end - p);
        std::memcpy(out, p, n);
        return out + n;
    }
    if (exponent >= 0) {  // digits beyond the shortest ones are zeros, as Qt writes them
        for (int k = 0; k <= exponent; ++k)
            *out++ = k < count ? digits[k] : '0';
        if (count > exponent + 1) {
            *out++ = '.';
            for (int k = exponent + 1; k < count; ++k)
                *out++ = digits[k];
        }
        return out;
    }
    *out++ = '0';
    *out++ = '.';
    for (int k = 0; k < -exponent - 1; ++k)
        *out++ = '0';
    std::memcpy(out, digits, static_cast<std::size_t>(count));
    return out + count;
}

}  // namespace curves::io
