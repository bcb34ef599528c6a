#include "core/scene/scene.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <variant>
#include <toml++/toml.h>

#include "core/input_error.hpp"
#include "core/scene/scene_schema.hpp"

namespace rbc::scene {

namespace {

std::string describe(const toml::node& n) {
  std::ostringstream o;
  if (n.is_string())
    o << '"' << n.as_string()->get() << '"';
  else if (n.is_table())
    o << "(a table)";
  else if (n.is_array())
    o << "(an array)";
  else if (n.is_integer())
    o << n.as_integer()->get();
  else if (n.is_floating_point())
    o << n.as_floating_point()->get();
  else if (n.is_boolean())
    o << (n.as_boolean()->get() ? "true" : "false");
  else
    o << "(a date/time)";
  return o.str();
}

std::string type_name(KeyType t) {
  switch (t) {
    case KeyType::real: return "a number";
    case KeyType::integer: return "an integer";
    case KeyType::text: return "a string";
    case KeyType::boolean: return "true or false";
  }
  return "";
}

[[noreturn]] void fail(const KeySpec& k, const std::string& value, const std::string& why) {
  throw InputError("scene key " + k.full() + " = " + value + ": " + why + "; allowed " + k.range_text() +
                   " (" + k.unit + ")");
}


void check_value(const KeySpec& k, const toml::node& n) {
  const std::string v = describe(n);
  switch (k.type) {
    case KeyType::real: {
      if (!n.is_number()) fail(k, v, "expected " + type_name(k.type));
      const double x = n.value<double>().value();
      if (!std::isfinite(x)) fail(k, v, "not a finite number");
      const bool lo_ok = k.min_open ? x > k.min : x >= k.min;
      const bool hi_ok = k.max_open ? x < k.max : x <= k.max;
      if (!lo_ok || !hi_ok) fail(k, v, "out of range");
      break;
    }
    case KeyType::integer: {
      if (!n.is_integer()) fail(k, v, "expected " + type_name(k.type));
      const double x = static_cast<double>(n.value<int64_t>().value());
      if (x < k.min || x > k.max) fail(k, v, "out of range");
      break;
    }
    case KeyType::text: {
      if (!n.is_string()) fail(k, v, "expected " + type_name(k.type));
      const std::string s = n.as_string()->get();
      bool ok = false;
      for (const auto& c : k.choices) ok = ok || c == s;
      if (!ok) fail(k, v, "not an allowed value");
      break;
    }
    case KeyType::boolean:
      if (!n.is_boolean()) fail(k, v, "expected " + type_name(k.type));
      break;
  }
}

// Parse the right-hand side of --set: a TOML value, or else a bare word taken as a string.
toml::table parse_override_value(const std::string& value) {
  try {
    return toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    toml::table t;
    t.insert("v", value);
    return t;
  }
}

void apply_override(toml::table& root, const std::string& ov) {
  const auto eq = ov.find('=');
  const auto dot = ov.find('.');
  if (eq != std::string::npos && ov.compare(0, eq, "name") == 0) {  // the one top-level key
    toml::table parsed = parse_override_value(ov.substr(eq + 1));
    root.insert_or_assign("name", *parsed.get("v"));
    return;
  }
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw InputError("--set " + ov + ": expected section.key=value (or name=...), e.g. --set shear.f_in=0.5");
  const std::string section = ov.substr(0, dot), key = ov.substr(dot + 1, eq - dot - 1);
  const std::string value = ov.substr(eq + 1);
  if (!find_key(section, key))
    throw InputError("--set " + ov + ": unknown scene key " + section + "." + key + "; did you mean " +
                     nearest_key(section + "." + key) + "?");
  toml::table parsed = parse_override_value(value);
  if (!root.contains(section)) root.insert(section, toml::table{});
  root[section].as_table()->insert_or_assign(key, *parsed.get("v"));
}

template <class T>
T get(const toml::table& root, const char* section, const char* key) {
  const KeySpec* k = find_key(section, key);
  if (auto n = root.at_path(std::string(section) + "." + key); n) return n.value<T>().value();
  return toml::parse("v = " + k->def)["v"].value<T>().value();
}

}  // namespace

std::string default_scene_toml() {
  return R"(# Built-in default scene (scripts/demo): one red blood cell in small-amplitude oscillatory
# shear at the paper's cell parameters (Ca0 = 0.05, lambda = 5, C = 100, kb = 5e-19 J, Re = 0.2),
# at a low resolution that runs in about a minute on 2 cores: 4 nodes per radius, a level-2 mesh,
# a 3 x 4 x 3 a0 box. The run prints |mu_sp|amp, delta, eta' and eta'' of the DFT analysis.
name = "default-rbc-saos"
[domain]
a0_nodes = 4
H = 4.0
Lx = 3.0
Lz = 3.0
[fluid]
Re = 0.2
tau0 = 1.0
[shear]
mode = "oscillatory"
f_in = 0.2
t_end = 100.0
samples_per_period = 100
[cells]
count = 1
shape = "rbc"
mesh_level = 2
law = "skalak"
C = 100.0
Ca0 = 0.05
lambda = 5.0
kb = 5e-19
)";
}

Scene load_scene_text(const std::string& text, const std::string& source,
                      const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << source << ": TOML syntax error at line " << e.source().begin.line << ": " << e.description();
    throw InputError(o.str());
  }
  for (const auto& ov : overrides) apply_override(root, ov);

  // Every key present must be known, of the right type and in range.
  std::string name = "scene";
  for (auto&& [sec, node] : root) {
    const std::string s(sec.str());
    if (s == "name") {
      if (!node.is_string()) throw InputError("scene key name = " + describe(node) + ": expected a string");
      name = node.as_string()->get();
      continue;
    }
    if (!node.is_table()) {
      throw InputError("scene: top-level key '" + s + "' is not a section; did you mean " + nearest_key(s) +
                       "? (keys live in sections: [domain] [fluid] [shear] [cells] [gpu] [output])");
    }
    for (auto&& [key, value] : *node.as_table()) {
      const std::string k(key.str());
      const KeySpec* spec = find_key(s, k);
      if (!spec)
        throw InputError("scene: unknown key " + s + "." + k + " = " + describe(value) + "; did you mean " +
                         nearest_key(s + "." + k) + "?");
      check_value(*spec, value);
    }
  }

  // Every key of the schema sets its Scene member: the value given, else the schema's default.
  Scene sc;
  sc.name = name;
  for (const KeySpec& k : schema()) {
    const char *sec = k.section.c_str(), *key = k.key.c_str();
    std::visit(
        [&](auto Scene::*m) {
          using T = std::remove_reference_t<decltype(sc.*m)>;
          if constexpr (std::is_same_v<T, int>)
            sc.*m = static_cast<int>(get<int64_t>(root, sec, key));
          else
            sc.*m = get<T>(root, sec, key);
        },
        k.member);
  }
  return sc;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  if (path == "default" || path == "builtin:default")
    return load_scene_text(default_scene_toml(), "builtin:default", overrides);
  std::ifstream in(path);
  if (!in) throw InputError("scene file " + path + ": cannot be read (no such file?)");
  std::stringstream buf;
  buf << in.rdbuf();
  Scene sc = load_scene_text(buf.str(), path, overrides);
  if (sc.name == "scene") sc.name = std::filesystem::path(path).stem().string();
  return sc;
}

namespace {
// Shortest text that reads back to the same double, always with a decimal point (TOML float).
std::string toml_real(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
}  // namespace

std::string Scene::to_toml() const {
  std::ostringstream o;
  o << "# resolved scene (every key, defaults filled in); rbcrheo run accepts this file as is\n";
  o << "name = \"" << name << "\"\n";
  std::string section;
  for (const KeySpec& k : schema()) {  // in the schema's order, one [section] header each
    if (k.section != section) o << "[" << (section = k.section) << "]\n";
    o << k.key << " = ";
    std::visit(
        [&](auto Scene::*m) {
          const auto& v = this->*m;
          using T = std::remove_cv_t<std::remove_reference_t<decltype(v)>>;
          if constexpr (std::is_same_v<T, double>)
            o << toml_real(v);
          else if constexpr (std::is_same_v<T, std::string>)
            o << '"' << v << '"';
          else if constexpr (std::is_same_v<T, bool>)
            o << (v ? "true" : "false");
          else
            o << v;
        },
        k.member);
    o << "\n";
  }
  return o.str();
}

}  // namespace rbc::scene
