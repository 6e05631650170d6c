// The JSON writer of the tool's reports (objects, strings, numbers) in the order written,
// serialised by nlohmann-json (Debian nlohmann-json3-dev), indent two.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace ver::cli {

class JsonWriter {
 public:
  JsonWriter();

  /// Opens a nested object under `key`.
  void begin(std::string_view key);
  void end();

  /// Finite numbers in their shortest round-trip form; NaN and infinities are written as null.
  void number(std::string_view key, double value);
  void integer(std::string_view key, long long value);
  void string(std::string_view key, std::string_view value);
  /// {"value": value, "unit": unit}
  void quantity(std::string_view key, double value, std::string_view unit);

  /// The document, closed and terminated by a newline.
  std::string finish();

 private:
  nlohmann::ordered_json& slot(std::string_view key);

  nlohmann::ordered_json root_;
  std::vector<nlohmann::ordered_json*> open_;
};

}  // namespace ver::cli
