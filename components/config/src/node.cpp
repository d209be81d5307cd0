// config::Node over yaml-cpp: typed reads that name the file and the field, overrides, merges.
#include "passid/config/node.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace passid::config {

struct Node::Impl {
  YAML::Node node;
  bool present = false;
  std::string file, field;
};

namespace {

std::shared_ptr<Node::Impl> make(YAML::Node n, bool present, std::string file, std::string field) {
  auto impl = std::make_shared<Node::Impl>();
  impl->node = std::move(n);
  impl->present = present;
  impl->file = std::move(file);
  impl->field = std::move(field);
  return impl;
}

std::string join(const std::string& field, const std::string& key) {
  return field.empty() ? key : field + "." + key;
}

std::string flow(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

bool isIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

bool namedList(const YAML::Node& n) {
  if (!n.IsSequence()) return false;
  for (const auto& item : n)
    if (!item.IsMap() || !item["name"]) return false;
  return true;
}

YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& over) {
  if (!base || base.IsNull()) return YAML::Clone(over);
  if (base.IsMap() && over.IsMap()) {
    YAML::Node out = YAML::Clone(base);
    for (const auto& kv : over) {
      const std::string k = kv.first.as<std::string>();
      const YAML::Node b = base[k];
      out[k] = b ? mergeYaml(b, kv.second) : YAML::Clone(kv.second);
    }
    return out;
  }
  if (namedList(base) && namedList(over)) {
    YAML::Node out = YAML::Clone(base);
    for (const auto& item : over) {
      const std::string n = item["name"].as<std::string>();
      bool found = false;
      for (std::size_t i = 0; i < out.size(); ++i)
        if (out[i]["name"].as<std::string>() == n) {
          out[i] = mergeYaml(base[i], item);
          found = true;
        }
      if (!found) out.push_back(YAML::Clone(item));
    }
    return out;
  }
  return YAML::Clone(over);
}

}  // namespace

Node::Node() : impl_(make(YAML::Node(), false, "", "")) {}
Node::~Node() = default;
Node::Node(const Node&) = default;
Node& Node::operator=(const Node&) = default;
Node::Node(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}

Node Node::loadFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw ConfigError(path + ": cannot be read");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML (" + e.what() + ")");
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  return Node(make(root, true, path, ""));
}

Node Node::parse(const std::string& text, const std::string& file, const std::string& field) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": " + (field.empty() ? "" : field + ": ") + "not valid YAML (" +
                      e.what() + ")");
  }
  return Node(make(n, true, file, field));
}

Node Node::emptyMap(const std::string& file) {
  return Node(make(YAML::Node(YAML::NodeType::Map), true, file, ""));
}

const std::string& Node::file() const {
  return impl_->file;
}
const std::string& Node::field() const {
  return impl_->field;
}
std::string Node::fieldOf(const std::string& key) const {
  return join(impl_->field, key);
}

void Node::fail(const std::string& what) const {
  throw ConfigError(impl_->file + ": " + (impl_->field.empty() ? "" : impl_->field + ": ") + what);
}
void Node::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(impl_->file + ": " + fieldOf(key) + ": " + what);
}

bool Node::defined() const {
  return impl_->present && impl_->node.IsDefined();
}
bool Node::isNull() const {
  return !defined() || impl_->node.IsNull();
}
bool Node::isMap() const {
  return defined() && impl_->node.IsMap();
}
bool Node::isList() const {
  return defined() && impl_->node.IsSequence();
}
bool Node::isScalar() const {
  return defined() && impl_->node.IsScalar();
}
std::size_t Node::size() const {
  return isMap() || isList() ? impl_->node.size() : 0;
}
bool Node::has(const std::string& key) const {
  return !(*this)[key].isNull();
}

Node Node::operator[](const std::string& key) const {
  const std::string f = fieldOf(key);
  if (!isMap()) return Node(make(YAML::Node(), false, impl_->file, f));
  const YAML::Node& n = impl_->node;
  YAML::Node child = n[key];
  const bool present = child.IsDefined();
  return Node(make(present ? child : YAML::Node(), present, impl_->file, f));
}

Node Node::operator[](std::size_t i) const {
  const std::string f = impl_->field + "[" + std::to_string(i) + "]";
  if (!isList() || i >= impl_->node.size()) return Node(make(YAML::Node(), false, impl_->file, f));
  const YAML::Node& n = impl_->node;
  return Node(make(n[i], true, impl_->file, f));
}

std::vector<std::string> Node::keys() const {
  std::vector<std::string> out;
  if (!isMap()) return out;
  for (const auto& kv : impl_->node) out.push_back(kv.first.as<std::string>());
  return out;
}

std::vector<Node> Node::items() const {
  std::vector<Node> out;
  for (std::size_t i = 0; isList() && i < impl_->node.size(); ++i) out.push_back((*this)[i]);
  return out;
}

std::string Node::dump() const {
  return defined() ? flow(impl_->node) : "<missing>";
}
std::string Node::scalar() const {
  return isScalar() ? impl_->node.Scalar() : "";
}

double Node::anyNumber() const {
  if (!defined()) fail("missing");
  try {
    if (impl_->node.IsScalar()) return impl_->node.as<double>();
  } catch (const YAML::Exception&) {
  }
  fail("'" + dump() + "' is not a number");
}

double Node::number() const {
  const double x = anyNumber();
  if (!std::isfinite(x)) fail("value " + dump() + " is not finite");
  return x;
}

double Node::number(double fallback) const {
  return isNull() ? fallback : number();
}

double Node::inRange(double lo, double hi, double fallback) const {
  if (isNull()) return fallback;
  const double x = anyNumber();
  if (!std::isfinite(x) || x < lo || x > hi)
    fail(dump() + " is outside [" + num(lo) + ", " + num(hi) + "]");
  return x;
}

double Node::nonNegative(double fallback) const {
  const double x = number(fallback);
  if (!(x >= 0.0)) fail("value " + dump() + " must be >= 0");
  return x;
}

double Node::positive(double fallback) const {
  const double x = number(fallback);
  if (!(x > 0.0)) fail("value " + dump() + " must be > 0");
  return x;
}

int Node::integer(int fallback) const {
  if (isNull()) return fallback;
  try {
    if (impl_->node.IsScalar()) return impl_->node.as<int>();
  } catch (const YAML::Exception&) {
  }
  fail("'" + dump() + "' is not an integer");
}

std::string Node::text() const {
  if (!defined()) fail("missing");
  if (!impl_->node.IsScalar()) fail("'" + dump() + "' is not a single word");
  return impl_->node.as<std::string>();
}

std::string Node::text(const std::string& fallback) const {
  return isNull() ? fallback : text();
}

bool Node::flag() const {
  if (!defined()) fail("missing");
  try {
    if (impl_->node.IsScalar()) return impl_->node.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail("'" + dump() + "' is not true or false");
}

std::size_t Node::choice(const std::vector<std::string>& words, std::size_t fallback) const {
  if (isNull()) return fallback;
  const std::string word = text();
  for (std::size_t i = 0; i < words.size(); ++i)
    if (words[i] == word) return i;
  std::string known;
  for (std::size_t i = 0; i < words.size(); ++i)
    known += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  fail("'" + word + "' is not " + known);
}

bool Node::flag(bool fallback) const {
  return isNull() ? fallback : flag();
}

std::vector<double> Node::numbers(std::size_t n) const {
  if (!isList() || size() != n)
    fail("'" + dump() + "' is not a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back((*this)[i].number());
  return out;
}

void Node::onlyKeys(const std::vector<std::string>& known) const {
  if (!isMap()) return;
  for (const std::string& k : keys()) {
    bool ok = false;
    for (const auto& n : known) ok = ok || n == k;
    if (ok) continue;
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    fail(k, "unknown key (known: " + list + ")");
  }
}

Node Node::clone() const {
  return Node(make(YAML::Clone(impl_->node), impl_->present, impl_->file, impl_->field));
}

void Node::set(const std::string& key, const Node& value) {
  if (!isMap()) fail("is not a map");
  impl_->node[key] = value.impl_->node;
}

void Node::set(const std::string& key, double value) {
  if (!isMap()) fail("is not a map");
  impl_->node[key] = value;
}

void Node::push(const Node& value) {
  if (!isList()) fail("is not a list");
  impl_->node.push_back(value.impl_->node);
}

Node Node::merged(const Node& base, const Node& over) {
  return Node(make(mergeYaml(base.impl_->node, over.impl_->node), true, base.impl_->file,
                   base.impl_->field));
}

void applySets(Node& root, const std::vector<std::string>& sets, const SetRules& rules) {
  for (const std::string& assignment : sets) {
    const auto eq = assignment.find('=');
    const std::string key = assignment.substr(0, eq);
    if (!rules.scope.empty() && key != rules.scope && key.rfind(rules.scope + ".", 0) != 0)
      continue;  // another component's key
    const std::string where = root.file() + ": override '" + assignment + "'";
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(where + ": is not key=value (key.path=value)");
    const std::string text = assignment.substr(eq + 1);
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
      const auto dot = key.find('.', start);
      parts.push_back(key.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw ConfigError(where + ": value '" + text + "' is not YAML (" + e.what() + ")");
    }
    YAML::Node cur = root.impl_->node;
    std::string walked;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string& p = parts[i];
      const bool last = i + 1 == parts.size();
      const std::string here = walked.empty() ? p : walked + "." + p;
      if (p.empty()) throw ConfigError(where + ": empty key");
      if (cur.IsSequence()) {
        // an entry by index, or by its `name` (lists of named maps: tasks, contacts, bodies)
        std::size_t idx = cur.size();
        if (isIndex(p)) {
          idx = std::stoul(p);
        } else {
          std::string names;
          for (std::size_t k = 0; k < cur.size() && idx == cur.size(); ++k) {
            const YAML::Node entry = cur[k];
            if (entry.IsMap() && entry["name"] && entry["name"].IsScalar()) {
              if (entry["name"].Scalar() == p) idx = k;
              names += (names.empty() ? "" : ", ") + entry["name"].Scalar();
            }
          }
          if (idx == cur.size())
            throw ConfigError(where + ": " + walked + " is a list with no entry named '" + p + "'" +
                              (names.empty() ? "" : " (names: " + names + ")"));
        }
        if (idx >= cur.size())
          throw ConfigError(where + ": " + walked + " has " + std::to_string(cur.size()) +
                            " entries, no index " + p);
        if (last) {
          cur[idx] = value;
          break;
        }
        YAML::Node next = cur[idx];
        cur.reset(next);
      } else if (cur.IsMap()) {
        const YAML::Node& ccur = cur;
        if (last) {
          cur[p] = value;
          break;
        }
        if (!ccur[p]) {
          if (!rules.create_missing) throw ConfigError(where + ": no key '" + here + "'");
          cur[p] = YAML::Node(YAML::NodeType::Map);
        }
        YAML::Node next = cur[p];
        cur.reset(next);
      } else {
        throw ConfigError(where + ": " + walked + " is a value, not a map or a list");
      }
      walked = here;
    }
  }
}

}  // namespace passid::config
