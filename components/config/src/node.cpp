// config::Node over yaml-cpp: typed reads that name the file and the field, overrides, merges.
#include "passid/config/node.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace passid::config {

namespace {
/// Where the values of a document under a field came from when that is not the document's
/// file: (field path, source), e.g. ("tasks[0].kp", "--set controller.tasks.0.kp=1e12"); the
/// longest path that covers a field names its source (the later one on a tie).
using Origins = std::vector<std::pair<std::string, std::string>>;
}  // namespace

struct Node::Impl {
  YAML::Node node;
  bool present = false;
  std::string file, field;
  std::shared_ptr<Origins> origins;  ///< shared by every handle on the document
};

namespace {

std::shared_ptr<Node::Impl> make(YAML::Node n, bool present, std::string file, std::string field,
                                 std::shared_ptr<Origins> origins = nullptr) {
  auto impl = std::make_shared<Node::Impl>();
  impl->node = std::move(n);
  impl->present = present;
  impl->file = std::move(file);
  impl->field = std::move(field);
  impl->origins = origins ? std::move(origins) : std::make_shared<Origins>();
  return impl;
}

/// `path` is `field` or one of its parents ("" covers everything).
bool covers(const std::string& path, const std::string& field) {
  if (path.empty() || path == field) return true;
  return field.size() > path.size() && field.compare(0, path.size(), path) == 0 &&
         (field[path.size()] == '.' || field[path.size()] == '[');
}

/// The source of the value at `field`: its origin, else the document's file.
std::string sourceAt(const Node::Impl& impl, const std::string& field) {
  const std::string* best = nullptr;
  std::size_t best_len = 0;
  for (const auto& [path, source] : *impl.origins)
    if (covers(path, field) && (best == nullptr || path.size() >= best_len)) {
      best = &source;
      best_len = path.size();
    }
  return best ? *best : impl.file;
}

/// `path`, under `from`, moved to under `at`.
std::string rebase(const std::string& at, const std::string& from, const std::string& path) {
  std::string rest = path.substr(from.size());
  if (!rest.empty() && rest[0] == '.') rest.erase(0, 1);
  if (rest.empty()) return at;
  return rest[0] == '[' || at.empty() ? at + rest : at + "." + rest;
}

/// Edits from one key to another: insertions, deletions, substitutions and swaps of two
/// neighbours (optimal string alignment distance), for "did you mean".
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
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

/// (field in the result, field in `over`) of each value the merge took from `over` whole.
using Taken = std::vector<std::pair<std::string, std::string>>;

YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& over, const std::string& at,
                     const std::string& from, Taken& taken) {
  if (base && !base.IsNull() && base.IsMap() && over.IsMap()) {
    YAML::Node out = YAML::Clone(base);
    for (const auto& kv : over) {
      const std::string k = kv.first.as<std::string>();
      const YAML::Node b = base[k];
      if (b) {
        out[k] = mergeYaml(b, kv.second, join(at, k), join(from, k), taken);
      } else {
        out[k] = YAML::Clone(kv.second);
        taken.emplace_back(join(at, k), join(from, k));
      }
    }
    return out;
  }
  if (base && namedList(base) && namedList(over)) {
    YAML::Node out = YAML::Clone(base);
    for (std::size_t j = 0; j < over.size(); ++j) {
      const YAML::Node item = over[j];
      const std::string n = item["name"].as<std::string>();
      const std::string item_from = from + "[" + std::to_string(j) + "]";
      bool found = false;
      for (std::size_t i = 0; i < out.size(); ++i)
        if (out[i]["name"].as<std::string>() == n) {
          out[i] = mergeYaml(base[i], item, at + "[" + std::to_string(i) + "]", item_from, taken);
          found = true;
        }
      if (!found) {
        taken.emplace_back(at + "[" + std::to_string(out.size()) + "]", item_from);
        out.push_back(YAML::Clone(item));
      }
    }
    return out;
  }
  taken.emplace_back(at, from);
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

std::string Node::source() const {
  return sourceAt(*impl_, impl_->field);
}

void Node::fail(const std::string& what) const {
  throw ConfigError(source() + ": " + (impl_->field.empty() ? "" : impl_->field + ": ") + what);
}
void Node::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(sourceAt(*impl_, fieldOf(key)) + ": " + fieldOf(key) + ": " + what);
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
  if (!isMap()) return Node(make(YAML::Node(), false, impl_->file, f, impl_->origins));
  const YAML::Node& n = impl_->node;
  YAML::Node child = n[key];
  const bool present = child.IsDefined();
  return Node(make(present ? child : YAML::Node(), present, impl_->file, f, impl_->origins));
}

Node Node::operator[](std::size_t i) const {
  const std::string f = impl_->field + "[" + std::to_string(i) + "]";
  if (!isList() || i >= impl_->node.size())
    return Node(make(YAML::Node(), false, impl_->file, f, impl_->origins));
  const YAML::Node& n = impl_->node;
  return Node(make(n[i], true, impl_->file, f, impl_->origins));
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
    std::string list, nearest;
    std::size_t nearest_distance = 3;  // at most two edits away: a typo, not another word
    for (const auto& n : known) {
      list += (list.empty() ? "" : ", ") + n;
      if (const std::size_t d = editDistance(k, n); d < nearest_distance) {
        nearest_distance = d;
        nearest = n;
      }
    }
    fail(k, "unknown key" + (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)") +
                " (known: " + list + ")");
  }
}

Node Node::clone() const {
  return Node(make(YAML::Clone(impl_->node), impl_->present, impl_->file, impl_->field,
                   std::make_shared<Origins>(*impl_->origins)));
}

void Node::set(const std::string& key, const Node& value) {
  if (!isMap()) fail("is not a map");
  impl_->node[key] = value.impl_->node;
  // the value keeps its sources: its file, and the origins under it, now under `key`
  const std::string at = fieldOf(key);
  Origins added;
  if (value.impl_->file != impl_->file) added.emplace_back(at, value.impl_->file);
  const std::string& from = value.impl_->field;
  for (const auto& [path, source] : *value.impl_->origins)
    if (covers(from, path)) added.emplace_back(rebase(at, from, path), source);
  impl_->origins->insert(impl_->origins->end(), added.begin(), added.end());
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
  Taken taken;
  YAML::Node out =
      mergeYaml(base.impl_->node, over.impl_->node, base.impl_->field, over.impl_->field, taken);
  // the sources: base's, except under what over replaced; over's values from over's sources
  auto origins = std::make_shared<Origins>();
  for (const auto& o : *base.impl_->origins) {
    bool replaced = false;
    for (const auto& t : taken) replaced = replaced || covers(t.first, o.first);
    if (!replaced) origins->push_back(o);
  }
  for (const auto& [at, from] : taken) {
    origins->emplace_back(at, sourceAt(*over.impl_, from));
    for (const auto& [path, source] : *over.impl_->origins)
      if (covers(from, path)) origins->emplace_back(rebase(at, from, path), source);
  }
  return Node(make(out, true, base.impl_->file, base.impl_->field, origins));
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
    std::string walked, at = root.impl_->field;  // at: the field path, list entries by index
    const std::string source = "--set " + rules.shown_prefix + assignment;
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
        at.append(1, '[').append(std::to_string(idx)).append(1, ']');
        if (last) {
          cur[idx] = value;
          root.impl_->origins->emplace_back(at, source);
          break;
        }
        YAML::Node next = cur[idx];
        cur.reset(next);
      } else if (cur.IsMap()) {
        const YAML::Node& ccur = cur;
        at = join(at, p);
        if (last) {
          cur[p] = value;
          root.impl_->origins->emplace_back(at, source);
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
