#pragma once
// Reading yaml-cpp trees with FILE:LINE:COL errors (internal to fish::config).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fish::config::internal {

/// Thrown inside fish::config only; the public functions turn it into sim::Error.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One parsed file: its name for messages and the nodes that --set overrides replaced.
class Doc {
 public:
  explicit Doc(std::string file) : file_(std::move(file)) {}
  /// A document held in memory (a Python dict as YAML): `name` is what messages call it, and
  /// relative file names in it are resolved from the current folder.
  Doc(std::string name, std::string text) : file_(std::move(name)), text_(std::move(text)) {}
  const std::string& file() const { return file_; }
  /// The folder relative file names are resolved from: the file's ("" = the current folder).
  std::string Folder() const;
  /// The in-memory text, when the doc is not a file.
  const std::optional<std::string>& text() const { return text_; }
  /// Remembers that node and everything below it came from the override text (for messages).
  void AddOverride(const YAML::Node& node, const std::string& text) {
    overrides_.emplace_back(node, text);
    if (node.IsMap())
      for (const auto& kv : node) {
        AddOverride(kv.first, text);
        AddOverride(kv.second, text);
      }
    if (node.IsSequence())
      for (const auto& item : node) AddOverride(item, text);
  }
  /// Remembers that node and everything below it came from `file` (a base file, base_yaml.cpp),
  /// so that messages about them name that file; `from` says where each node of the base came
  /// from in turn (its own bases).
  void AddOrigin(const YAML::Node& node, const Doc& from);
  /// The file a node was written in: this doc's file, or the base file it came from.
  const std::string& FileOf(const YAML::Node& node) const;
  /// The folder relative file names written at node are resolved from (FileOf's folder).
  std::string FolderOf(const YAML::Node& node) const;
  /// "FILE:LINE:COL: message" at node (1-based), or "--set K=V: message".
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& message) const;
  /// "FILE:LINE:COL: message" at a mark.
  [[noreturn]] void FailAt(const YAML::Mark& mark, const std::string& message) const;

 private:
  std::string file_;
  std::optional<std::string> text_;
  std::vector<std::pair<YAML::Node, std::string>> overrides_;
  std::vector<std::pair<YAML::Node, std::string>> origins_;  // nodes of base files
};

/// A mapping whose keys are checked: duplicates on construction, unknown keys by Done().
class MapReader {
 public:
  /// what names the mapping in messages ("simulation"); keys: every key it may hold. Duplicate
  /// and unknown keys (with the closest valid one as a suggestion) are reported here, before
  /// any value is read.
  MapReader(const Doc& doc, const YAML::Node& node, std::string what,
            std::vector<std::string> keys);
  /// The value of key, or an undefined node when absent. Marks the key as known.
  YAML::Node Get(const std::string& key);
  /// The value of key; an error when absent.
  YAML::Node Require(const std::string& key);
  /// Fails on the first key present that Get/Require never asked for (a valid key that does not
  /// apply here, such as a glide's speed).
  void Done() const;
  const YAML::Node& node() const { return node_; }
  /// Where to report a key: the key itself, or its value when an override created the key.
  static YAML::Node Locate(const YAML::const_iterator::value_type& kv);

 private:
  const Doc& doc_;
  YAML::Node node_;
  std::string what_;
  std::vector<std::string> keys_;
  std::set<std::string> known_;
};

/// A finite number in [lo, hi] (inclusive ends unless open_lo / open_hi).
double ReadNumber(const Doc& doc, const YAML::Node& node, const std::string& what, double lo,
                  double hi, bool open_lo = false, bool open_hi = false);
/// An integer in [lo, hi].
int ReadInt(const Doc& doc, const YAML::Node& node, const std::string& what, int lo, int hi);
/// A whole number in [lo, hi] written as an integer or as a number with no fraction (100, 1e3).
/// The range is checked before the fraction, so 1e9 is refused as out of range (before any use
/// of it) and 2.5 as not whole. Integer literals are exact up to 2^63, others up to 2^53.
std::int64_t ReadWholeNumber(const Doc& doc, const YAML::Node& node, const std::string& what,
                             std::int64_t lo, std::int64_t hi);
/// A boolean (true/false).
bool ReadBool(const Doc& doc, const YAML::Node& node, const std::string& what);
/// A string scalar.
std::string ReadString(const Doc& doc, const YAML::Node& node, const std::string& what);
/// One of the given words; the message lists them.
int ReadChoice(const Doc& doc, const YAML::Node& node, const std::string& what,
               const std::vector<std::string>& choices);
/// A sequence (of any length unless size >= 0).
void RequireSequence(const Doc& doc, const YAML::Node& node, const std::string& what,
                     int size = -1);

/// The shortest text that reads back as exactly v (std::to_chars), for emitting numbers.
std::string Num(double v);

/// Loads a file's YAML; syntax errors and unreadable files become FILE:LINE:COL errors. A
/// top-level `base: FILE` is resolved (base_yaml.cpp): the result is the base's tree with this
/// file's keys laid over it, and the doc remembers which nodes came from which file.
YAML::Node LoadYamlFile(Doc& doc);
/// One file's (or in-memory doc's) YAML as written, `base` not resolved.
YAML::Node LoadYamlTree(const Doc& doc);

/// Applies one override, already split into path and value, to the tree rooted at root (a
/// fish-file override arrives with its leading "fish" removed); text is the whole --set text.
void ApplyOverride(Doc& doc, YAML::Node root, const std::string& text,
                   const std::vector<std::string>& path, const std::string& value);
/// Splits "a.b.c=v" into ({a, b, c}, v); an error when malformed.
std::pair<std::vector<std::string>, std::string> SplitOverride(const std::string& text);

}  // namespace fish::config::internal
