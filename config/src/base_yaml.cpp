// `base: FILE` in fish and scenario files (docs/scenarios.md, Starting from another file): the
// file named is read first (its own base before it), then this file's keys are laid over it.
// Mappings merge key by key, at every depth; a list or a single value replaces the base's as a
// whole (a schedule is one list: writing it replaces the base's schedule). Every node keeps the
// file and position it was written at, so that messages name the right file.

#include <filesystem>
#include <string>
#include <vector>

#include "fish/config/search_path.h"
#include "yaml_doc.h"

namespace fish::config::internal {
namespace {

namespace fs = std::filesystem;

// A file's identity for cycle detection: symbolic links, "." and ".." resolved.
std::string Identity(const std::string& file) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::path(file), ec);
  return ec ? fs::path(file).lexically_normal().string() : p.string();
}

// Lays base's keys under over's: keys over has win; mappings on both sides merge.
void Overlay(YAML::Node over, const YAML::Node& base) {
  for (const auto& kv : base) {
    const std::string key = kv.first.Scalar();
    // (A default YAML::Node is a defined null: a flag says whether the key was found.)
    YAML::Node mine;
    bool found = false;
    for (const auto& okv : over)
      if (okv.first.IsScalar() && okv.first.Scalar() == key) {
        mine = okv.second;
        found = true;
      }
    if (!found)
      over[key] = kv.second;
    else if (mine.IsMap() && kv.second.IsMap())
      Overlay(mine, kv.second);
  }
}

// The files being read, outermost first (for cycles): identity and name as given.
struct Chain {
  std::vector<std::string> ids, names;
};

YAML::Node LoadResolved(Doc& doc, Chain& chain) {
  YAML::Node root = LoadYamlTree(doc);
  if (!root.IsMap()) return root;
  YAML::Node base_node;
  bool has_base = false;
  for (const auto& kv : root)
    if (kv.first.IsScalar() && kv.first.Scalar() == "base") {
      base_node = kv.second;
      has_base = true;
    }
  if (!has_base) return root;

  const std::string written = ReadString(doc, base_node, "base (the file this one starts from)");
  const std::optional<std::string> found = FindDataFile(written, doc.Folder());
  if (!found) {
    const fs::path here = fs::path(doc.Folder()) / written;
    doc.Fail(base_node, "base file '" + written + "' not found (looked for " +
                            here.lexically_normal().string() + " and in the search path)");
  }
  const std::string id = Identity(*found);
  for (size_t k = 0; k < chain.ids.size(); ++k)
    if (chain.ids[k] == id) {
      std::string cycle;
      for (size_t j = k; j < chain.names.size(); ++j) cycle += chain.names[j] + " -> ";
      doc.Fail(base_node, "base files form a cycle: " + cycle + *found);
    }
  chain.ids.push_back(id);
  chain.names.push_back(*found);
  Doc base_doc(*found);
  const YAML::Node base_root = LoadResolved(base_doc, chain);
  chain.ids.pop_back();
  chain.names.pop_back();
  if (!base_root.IsMap())
    base_doc.Fail(base_root, "a base file must be a mapping of keys to values");

  root.remove("base");
  doc.AddOrigin(base_root, base_doc);
  Overlay(root, base_root);
  return root;
}

}  // namespace

YAML::Node LoadYamlFile(Doc& doc) {
  Chain chain;
  chain.ids.push_back(doc.text() ? doc.file() : Identity(doc.file()));
  chain.names.push_back(doc.file());
  return LoadResolved(doc, chain);
}

}  // namespace fish::config::internal
