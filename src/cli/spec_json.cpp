// A SPEC as JSON and back; conventions in spec_json.hpp.
#include "spec_json.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "plant_spec.hpp"
#include "spec_fields.hpp"

namespace twodof::cli {
namespace {

using nlohmann::json;

constexpr int kMaxDepth = 8;

json node_to_json(const toml::node& n, const std::string& where) {
  if (const toml::table* t = n.as_table()) {
    json o = json::object();
    for (const auto& [k, v] : *t) o[std::string(k.str())] = node_to_json(v, field_name(where, k.str()));
    return o;
  }
  if (const toml::array* a = n.as_array()) {
    json o = json::array();
    for (std::size_t i = 0; i < a->size(); ++i)
      o.push_back(node_to_json((*a)[i], where + "[" + std::to_string(i) + "]"));
    return o;
  }
  if (n.is_string()) return *n.value<std::string>();
  if (n.is_boolean()) return *n.value<bool>();
  if (n.is_integer()) return *n.value<std::int64_t>();
  if (n.is_floating_point()) {
    const double v = *n.value<double>();
    if (!std::isfinite(v)) throw SpecError(where, "must be finite");
    return v;
  }
  throw SpecError(where, "a date or time is not a SPEC value");
}

std::string key_where(const std::string& where, const std::string& key) { return field_name(where, key); }

template <class Sink>
void json_value(const json& v, const std::string& where, int depth, Sink&& put);

toml::table json_table(const json& o, const std::string& where, int depth) {
  toml::table t;
  // (not a structured binding: clang 14, the fuzz and sanitizer builds' compiler, cannot capture one)
  for (const auto& item : o.items()) {
    const std::string& k = item.key();
    json_value(item.value(), key_where(where, k), depth + 1,
               [&](auto&& x) { t.insert_or_assign(k, std::forward<decltype(x)>(x)); });
  }
  return t;
}

toml::array json_array(const json& a, const std::string& where, int depth) {
  toml::array out;
  for (std::size_t i = 0; i < a.size(); ++i)
    json_value(a[i], where + "[" + std::to_string(i) + "]", depth + 1,
               [&](auto&& x) { out.push_back(std::forward<decltype(x)>(x)); });
  return out;
}

template <class Sink>
void json_value(const json& v, const std::string& where, int depth, Sink&& put) {
  if (depth > kMaxDepth) throw SpecError(where, "nested deeper than " + std::to_string(kMaxDepth) + " levels");
  switch (v.type()) {
    case json::value_t::object: put(json_table(v, where, depth)); return;
    case json::value_t::array: put(json_array(v, where, depth)); return;
    case json::value_t::string: put(v.get<std::string>()); return;
    case json::value_t::boolean: put(v.get<bool>()); return;
    case json::value_t::number_integer: put(v.get<std::int64_t>()); return;
    case json::value_t::number_unsigned: {
      const auto u = v.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        throw SpecError(where, "integer too large for TOML (at most 2^63 - 1)");
      put(static_cast<std::int64_t>(u));
      return;
    }
    case json::value_t::number_float: put(v.get<double>()); return;
    default: throw SpecError(where, "null is not a SPEC value");
  }
}

}  // namespace

json spec_to_json(const toml::table& spec) { return node_to_json(spec, ""); }

toml::table spec_from_json(const json& spec) {
  if (!spec.is_object()) throw SpecError("SPEC", "must be a table (a JSON object)");
  return json_table(spec, "", 0);
}

std::string spec_toml_text(const toml::table& spec, const std::string& header) {
  std::ostringstream os;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) os << "# " << line << "\n";
  if (!header.empty()) os << "\n";
  os << toml::toml_formatter(spec) << "\n";
  return os.str();
}

}  // namespace twodof::cli
