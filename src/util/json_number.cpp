#include "util/json_number.hpp"

#include <cmath>

#include <fmt/format.h>

#include "util/errors.hpp"

namespace agvroute {

std::string json_shown(const nlohmann::json& value) {
  if (value.is_array()) return value.empty() ? "[]" : fmt::format("an array of {}", value.size());
  if (value.is_object()) return value.empty() ? "{}" : fmt::format("an object of {} keys", value.size());
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

namespace {

std::string shown(const nlohmann::json& value) { return json_shown(value); }

}  // namespace

std::int64_t json_integer(const nlohmann::json& value, std::int64_t low, std::int64_t high, const std::string& where,
                          const std::string& item) {
  auto refuse = [&]() -> std::int64_t {
    fail_input(where, fmt::format("{} must be a whole number from {} to {}, got {}", item, low, high, shown(value)));
  };
  if (value.is_number_unsigned()) {
    const std::uint64_t v = value.get<std::uint64_t>();
    if (high < 0 || v > static_cast<std::uint64_t>(high) || static_cast<std::int64_t>(v) < low) return refuse();
    return static_cast<std::int64_t>(v);
  }
  if (value.is_number_integer()) {
    const std::int64_t v = value.get<std::int64_t>();
    if (v < low || v > high) return refuse();
    return v;
  }
  if (value.is_number_float()) {
    const double d = value.get<double>();
    // Compare as doubles first: only then is the conversion defined.
    if (!(std::floor(d) == d && std::abs(d) < 9e18 && d >= static_cast<double>(low) && d <= static_cast<double>(high)))
      return refuse();
    const auto v = static_cast<std::int64_t>(d);
    if (v < low || v > high) return refuse();
    return v;
  }
  return refuse();
}

int json_int(const nlohmann::json& value, int low, int high, const std::string& where, const std::string& item) {
  return static_cast<int>(json_integer(value, low, high, where, item));
}

double json_number(const nlohmann::json& value, double low, double high, const std::string& where,
                   const std::string& item) {
  if (value.is_number()) {
    const double d = value.get<double>();
    if (std::isfinite(d) && d >= low && d <= high) return d;
  }
  fail_input(where, fmt::format("{} must be a number from {} to {}, got {}", item, low, high, shown(value)));
}

std::string json_string_field(const nlohmann::json& object, const char* key, const std::string& fallback,
                              const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (!it->is_string()) fail_input(where, fmt::format("\"{}\" must be a string, got {}", key, shown(*it)));
  return it->get<std::string>();
}

bool json_bool_field(const nlohmann::json& object, const char* key, bool fallback, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (!it->is_boolean()) fail_input(where, fmt::format("\"{}\" must be true or false, got {}", key, shown(*it)));
  return it->get<bool>();
}

}  // namespace agvroute
