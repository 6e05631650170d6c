#include "driver_stub/cli/json.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ver::cli {

JsonWriter::JsonWriter() : out_("{"), empty_{true} {}

void JsonWriter::key(std::string_view name) {
  if (!empty_.back()) out_ += ',';
  empty_.back() = false;
  out_ += '\n';
  out_.append(2 * empty_.size(), ' ');
  out_ += json_quote(name);
  out_ += ": ";
}

void JsonWriter::begin(std::string_view name) {
  key(name);
  out_ += '{';
  empty_.push_back(true);
}

void JsonWriter::end() {
  const bool was_empty = empty_.back();
  empty_.pop_back();
  if (!was_empty) {
    out_ += '\n';
    out_.append(2 * empty_.size(), ' ');
  }
  out_ += '}';
}

void JsonWriter::number(std::string_view name, double value) {
  key(name);
  out_ += std::isfinite(value) ? fmt::format("{:.17g}", value) : std::string("null");
}

void JsonWriter::integer(std::string_view name, long long value) {
  key(name);
  out_ += fmt::format("{}", value);
}

void JsonWriter::string(std::string_view name, std::string_view value) {
  key(name);
  out_ += json_quote(value);
}

void JsonWriter::quantity(std::string_view name, double value, std::string_view unit) {
  begin(name);
  number("value", value);
  string("unit", unit);
  end();
}

std::string JsonWriter::finish() {
  while (!empty_.empty()) end();
  out_ += '\n';
  return std::move(out_);
}

}  // namespace ver::cli
