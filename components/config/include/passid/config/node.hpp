// A value of a configuration file with the file and the field it came from: passid's one YAML
// reader.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "passid/config/error.hpp"

namespace passid::config {

struct SetRules;

/// A handle on one value of a YAML document (a map, a list, a scalar, null, or absent), with the
/// file and the dotted field path it came from ("tasks[2].kp"), so that every reader names
/// both in its errors. Copies share the document (like yaml-cpp's nodes). Only this library
/// sees yaml-cpp.
class Node {
 public:
  Node();  ///< absent
  ~Node();
  Node(const Node&);
  Node& operator=(const Node&);

  /// The document of `path`; ConfigError "<path>: cannot be read" or "<path>: not valid YAML
  /// (...)". An empty file is an empty map.
  static Node loadFile(const std::string& path);
  /// The document of `text`; `file` and `field` name it in errors.
  static Node parse(const std::string& text, const std::string& file,
                    const std::string& field = "");
  /// An empty map named `file`.
  static Node emptyMap(const std::string& file);

  const std::string& file() const;  ///< the document's file
  const std::string& field() const;
  /// Where this value came from: the file it was read from (a merge keeps each value's file)
  /// or the `--set key=value` that put it there; errors name it.
  std::string source() const;
  /// field() + "." + key (or key at the top).
  std::string fieldOf(const std::string& key) const;
  /// ConfigError "<source>: <field>: <what>" (the key's field with the second form).
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  // shape
  bool defined() const;  ///< false for an absent key
  bool isNull() const;   ///< absent or null
  bool isMap() const;
  bool isList() const;
  bool isScalar() const;
  std::size_t size() const;                ///< entries of a map or a list, else 0
  bool has(const std::string& key) const;  ///< a map with this key, not null
  /// The value at `key` (absent when there is none) / at index `i` of a list.
  Node operator[](const std::string& key) const;
  Node operator[](std::size_t i) const;
  std::vector<std::string> keys() const;  ///< of a map, in the file's order
  std::vector<Node> items() const;        ///< of a list
  std::string dump() const;               ///< flow-style YAML of the value ("<missing>" if absent)
  std::string scalar() const;             ///< the scalar's text ("" otherwise)

  // typed reads of this value; errors name file, field and value
  double number() const;                 ///< finite; "'x' is not a number", "value x is not finite"
  double number(double fallback) const;  ///< absent or null: fallback
  /// A number in [lo, hi] (absent or null: fallback): "x is outside [lo, hi]".
  double inRange(double lo, double hi, double fallback) const;
  double nonNegative(double fallback) const;  ///< "value x must be >= 0"
  double positive(double fallback) const;     ///< "value x must be > 0"
  int integer(int fallback) const;            ///< "'x' is not an integer"
  std::string text() const;                   ///< a scalar: "missing", "'x' is not a single word"
  std::string text(const std::string& fallback) const;
  /// The index of this word in `words` (absent or null: fallback): "'x' is not a, b or c".
  std::size_t choice(const std::vector<std::string>& words, std::size_t fallback) const;
  bool flag() const;  ///< "'x' is not true or false"
  bool flag(bool fallback) const;
  std::vector<double> numbers(std::size_t n) const;  ///< a list of n finite numbers

  // changes (the document is shared: every handle on it sees them)
  Node clone() const;                                   ///< a deep copy, same file and field
  void set(const std::string& key, const Node& value);  ///< on a map
  void set(const std::string& key, double value);
  void push(const Node& value);  ///< on a list

  /// Deep merge of `over` into a copy of `base`: maps key by key, lists of named entries
  /// (maps with a `name`) entry by entry by name (new names appended), anything else replaced.
  /// The result keeps base's file and field.
  static Node merged(const Node& base, const Node& over);

  /// Fails on a key of this map that is not in `known`: "unknown key (did you mean 'b'?)
  /// (known: a, b, ...)", the suggestion when a known key is at most two edits away.
  void onlyKeys(const std::vector<std::string>& known) const;

  struct Impl;

 private:
  double anyNumber() const;  ///< a scalar that reads as a number, finite or not
  friend void applySets(Node& root, const std::vector<std::string>& sets, const SetRules& rules);
  explicit Node(std::shared_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;
};

/// One `--set key.path=value` override (value parsed as YAML; list entries by index, or by the
/// `name` of a list of named maps: tasks.posture.weight).
struct SetRules {
  /// Only keys under this top-level section apply ("" = all); the others belong to other
  /// components and are skipped unread.
  std::string scope;
  /// Missing maps on the way are created; otherwise the path must exist except its last key.
  bool create_missing = false;
  /// Put before the assignment where errors name the override as the value's source
  /// ("controller." for the part of an override that reaches the controller file).
  std::string shown_prefix;
};
/// Applies every override of `sets` to `root` in order; ConfigError "<file>: override
/// '<assignment>': <why>" naming the key that does not exist, the list without that index, or
/// the value that is not YAML ("... is not key=value (key.path=value)" without '=').
void applySets(Node& root, const std::vector<std::string>& sets, const SetRules& rules = {});

}  // namespace passid::config
