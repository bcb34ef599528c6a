#pragma once
// The scene schema: every key a scene may set, with its section, type, unit, default, allowed
// range and the Scene member it sets. Parsing, validation, the defaults, `rbcrheo info --keys`,
// the resolved scene.toml and docs/scenes.md are all generated from this one table: a new key
// is a Scene member and one entry here (docs/scenes.md).
#include <string>
#include <variant>
#include <vector>

#include "core/scene/scene.hpp"

namespace rbc::scene {

enum class KeyType { real, integer, text, boolean };

struct KeySpec {
  std::string section, key;
  KeyType type;
  std::string unit;
  std::string def;             // default, as TOML literal text
  double min = 0, max = 0;     // numeric range (real/integer)
  bool min_open = false, max_open = false;
  std::vector<std::string> choices;  // allowed values (text)
  std::string doc;
  std::variant<double Scene::*, int Scene::*, std::string Scene::*, bool Scene::*> member;  // the field it sets
  std::string full() const { return section + "." + key; }
  std::string range_text() const;  // e.g. "(0.5, 20]" or "one of: steady, oscillatory"
};

const std::vector<KeySpec>& schema();
const KeySpec* find_key(const std::string& section, const std::string& key);
// Nearest valid "section.key" by edit distance (for "did you mean ...?").
std::string nearest_key(const std::string& section_dot_key);
// docs/scenes.md body (markdown table per section).
std::string schema_markdown();

}  // namespace rbc::scene
