// The JSON writer of the run summary and timing files: objects, arrays, numbers, strings, in
// the order written, serialised by nlohmann-json (Debian nlohmann-json3-dev) with an indent of
// two; NaN and infinities are written as null, invalid UTF-8 replaced.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace ver::hydro {

class Json {
 public:
  void begin_object(std::string_view key = {});
  void end_object();
  void begin_array(std::string_view key);
  void end_array();
  void number(std::string_view key, double v);  // NaN / inf -> null
  void integer(std::string_view key, long long v);
  void string(std::string_view key, std::string_view v);
  void boolean(std::string_view key, bool v);
  /// The document, terminated by a newline (empty until the outer object is closed).
  const std::string& text() const { return out_; }

 private:
  nlohmann::ordered_json& add(std::string_view key, nlohmann::ordered_json value);
  nlohmann::ordered_json root_;
  std::vector<nlohmann::ordered_json*> open_;
  std::string out_;
};

}  // namespace ver::hydro
