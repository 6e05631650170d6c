// JSON text helpers shared by every writer of the product (CLI reports, run summaries).
#pragma once

#include <string>
#include <string_view>

namespace ver {

/// `text` as a JSON string literal, quotes included, with control characters escaped.
std::string json_quote(std::string_view text);

/// A number with 17 significant digits, or null when it is not finite.
std::string json_number(double value);

}  // namespace ver
