// A minimal pretty-printing JSON writer for the tool's reports (objects, strings, numbers).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/json_text.hpp"

namespace ver::cli {

class JsonWriter {
 public:
  JsonWriter();

  /// Opens a nested object under `key`.
  void begin(std::string_view key);
  void end();

  /// Finite numbers with 17 significant digits; NaN and infinities are written as null.
  void number(std::string_view key, double value);
  void integer(std::string_view key, long long value);
  void string(std::string_view key, std::string_view value);
  /// {"value": value, "unit": unit}
  void quantity(std::string_view key, double value, std::string_view unit);

  /// The document, closed and terminated by a newline.
  std::string finish();

 private:
  void key(std::string_view name);

  std::string out_;
  std::vector<bool> empty_;  // per open object: nothing written into it yet
};

}  // namespace ver::cli
