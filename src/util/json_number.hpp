#pragma once
// Numbers read from JSON files with their type and range checked first: nlohmann's get<int>()
// silently wraps a value that does not fit (4294967299 reads as 3) and converts floats and
// booleans without a word. Each helper throws InputError("WHERE: ITEM must be ...").
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace agvroute {

// A whole number in [low, high]: a JSON integer, or a float with no fractional part.
std::int64_t json_integer(const nlohmann::json& value, std::int64_t low, std::int64_t high, const std::string& where,
                          const std::string& item);
int json_int(const nlohmann::json& value, int low, int high, const std::string& where, const std::string& item);
// A finite number in [low, high].
double json_number(const nlohmann::json& value, double low, double high, const std::string& where,
                   const std::string& item);
// A value as an error message shows it: a scalar as JSON (cut at 40 characters), an array or
// object only by its kind and size, so a deeply nested one cannot exhaust the stack.
std::string json_shown(const nlohmann::json& value);
// A string field of an object (absent: `fallback`); present but not a string is an error.
std::string json_string_field(const nlohmann::json& object, const char* key, const std::string& fallback,
                              const std::string& where);
// A boolean field of an object (absent: `fallback`).
bool json_bool_field(const nlohmann::json& object, const char* key, bool fallback, const std::string& where);

}  // namespace agvroute
