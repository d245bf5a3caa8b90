#pragma once
// Reading law-file fields with errors that name the field by its dotted path (private to the runtime).
#include "friction_law/runtime/law_error.hpp"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace friction_law::runtime::json_fields {

using Json = nlohmann::ordered_json;

std::string join(const std::string& path, std::string_view key);
[[noreturn]] void fail(const std::string& field, const std::string& what);

// The object at `path`; every key must be one of `allowed`.
const Json& object(const Json& j, const std::string& path, std::initializer_list<std::string_view> allowed);
bool has(const Json& obj, std::string_view key);
const Json& member(const Json& obj, const std::string& path, std::string_view key); // required
double number(const Json& j, const std::string& path);                              // finite
std::string text(const Json& j, const std::string& path);
std::vector<double> numbers(const Json& j, const std::string& path); // array of finite

} // namespace friction_law::runtime::json_fields
