// A small JSON writer for the run summary (objects, arrays, numbers, strings).
#pragma once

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
  const std::string& text() const { return out_; }

 private:
  void prefix(std::string_view key);
  std::string out_;
  std::vector<bool> first_;
};

}  // namespace ver::hydro
