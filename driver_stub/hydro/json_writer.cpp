#include "driver_stub/hydro/json_writer.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ver::hydro {

namespace {

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(ch));
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace

void Json::prefix(std::string_view key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    out_ += '\n';
    out_ += std::string(2 * first_.size(), ' ');
  }
  if (!key.empty()) out_ += quoted(key) + ": ";
}

void Json::begin_object(std::string_view key) {
  prefix(key);
  out_ += '{';
  first_.push_back(true);
}

void Json::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ += '\n' + std::string(2 * first_.size(), ' ');
  out_ += '}';
  if (first_.empty()) out_ += '\n';
}

void Json::begin_array(std::string_view key) {
  prefix(key);
  out_ += '[';
  first_.push_back(true);
}

void Json::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ += '\n' + std::string(2 * first_.size(), ' ');
  out_ += ']';
}

void Json::number(std::string_view key, double v) {
  prefix(key);
  out_ += std::isfinite(v) ? fmt::format("{}", v) : "null";
}

void Json::integer(std::string_view key, long long v) {
  prefix(key);
  out_ += fmt::format("{}", v);
}

void Json::string(std::string_view key, std::string_view v) {
  prefix(key);
  out_ += quoted(v);
}

void Json::boolean(std::string_view key, bool v) {
  prefix(key);
  out_ += v ? "true" : "false";
}

}  // namespace ver::hydro
