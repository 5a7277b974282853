#include "engine/spec_error.h"

#include <charconv>
#include <cmath>

namespace curves::engine {

std::string SpecError::describe() const
{
    return field.empty() ? message : field + ": " + message;
}

std::string formatNumber(double value)
{
    if (std::isnan(value))
        return "nan";
    if (std::isinf(value))
        return value > 0 ? "inf" : "-inf";
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string displayNumber(double value, int digits)
{
    if (!std::isfinite(value))
        return formatNumber(value);
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value == 0.0 ? 0.0 : value, std::chars_format::general, digits);
    return std::string(buffer, result.ptr);
}

SpecError overflowError()
{
    return SpecError{"points", -1,
                     "the curve cannot be computed: its coordinates overflow (are some points "
                     "extremely far apart, or extremely close together?)"};
}

}  // namespace curves::engine
