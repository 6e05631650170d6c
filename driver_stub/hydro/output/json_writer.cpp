#include "driver_stub/hydro/output/json_writer.hpp"

#include <cmath>
#include <stdexcept>

namespace ver::hydro {

nlohmann::ordered_json& Json::add(std::string_view key, nlohmann::ordered_json value) {
  if (open_.empty()) {
    root_ = std::move(value);
    return root_;
  }
  nlohmann::ordered_json& parent = *open_.back();
  if (parent.is_array()) {
    parent.push_back(std::move(value));
    return parent.back();
  }
  nlohmann::ordered_json& slot = parent[std::string(key)];
  slot = std::move(value);
  return slot;
}

void Json::begin_object(std::string_view key) {
  open_.push_back(&add(key, nlohmann::ordered_json::object()));
}

void Json::end_object() {
  if (open_.empty()) throw std::logic_error("Json::end_object without an open object");
  open_.pop_back();
  if (open_.empty())
    out_ = root_.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void Json::begin_array(std::string_view key) {
  open_.push_back(&add(key, nlohmann::ordered_json::array()));
}

void Json::end_array() {
  if (open_.empty()) throw std::logic_error("Json::end_array without an open array");
  open_.pop_back();
}

void Json::number(std::string_view key, double v) {
  add(key, std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr));
}

void Json::integer(std::string_view key, long long v) {
  add(key, v);
}

void Json::string(std::string_view key, std::string_view v) {
  add(key, std::string(v));
}

void Json::boolean(std::string_view key, bool v) {
  add(key, v);
}

}  // namespace ver::hydro
