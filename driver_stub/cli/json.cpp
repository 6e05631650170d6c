#include "driver_stub/cli/json.hpp"

#include <cmath>

namespace ver::cli {

JsonWriter::JsonWriter() : root_(nlohmann::ordered_json::object()), open_{&root_} {}

nlohmann::ordered_json& JsonWriter::slot(std::string_view key) {
  return (*open_.back())[std::string(key)];
}

void JsonWriter::begin(std::string_view key) {
  nlohmann::ordered_json& s = slot(key);
  s = nlohmann::ordered_json::object();
  open_.push_back(&s);
}

void JsonWriter::end() {
  if (open_.size() > 1) open_.pop_back();
}

void JsonWriter::number(std::string_view key, double value) {
  slot(key) = std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json();
}

void JsonWriter::integer(std::string_view key, long long value) {
  slot(key) = value;
}

void JsonWriter::string(std::string_view key, std::string_view value) {
  slot(key) = std::string(value);
}

void JsonWriter::quantity(std::string_view key, double value, std::string_view unit) {
  begin(key);
  number("value", value);
  string("unit", unit);
  end();
}

std::string JsonWriter::finish() {
  open_.resize(1);
  return root_.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace ver::cli
