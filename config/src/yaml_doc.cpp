#include "yaml_doc.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fish/config/suggest.h"

namespace fish::config::internal {
namespace {

// The message with control characters (a NUL or an escape sequence read from a broken file) and
// bytes that are not UTF-8 as \xNN, so that it stays one printable line.
std::string Printable(const std::string& message) {
  std::string out;
  const size_t n = message.size();
  for (size_t i = 0; i < n;) {
    const auto u = static_cast<unsigned char>(message[i]);
    // The length of a UTF-8 sequence starting here (1 for ASCII), 0 if it is not one.
    size_t len = u < 0x80                 ? 1
                 : u >= 0xc2 && u <= 0xdf ? 2
                 : u >= 0xe0 && u <= 0xef ? 3
                 : u >= 0xf0 && u <= 0xf4 ? 4
                                          : 0;
    for (size_t k = 1; k < len; ++k)
      if (i + k >= n || (static_cast<unsigned char>(message[i + k]) & 0xc0) != 0x80) len = 0;
    if (len == 1 && u >= 0x20 && u != 0x7f) {
      out += message[i++];
    } else if (len > 1) {
      out.append(message, i, len);
      i += len;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
      ++i;
    }
  }
  return out;
}

}  // namespace

void Doc::AddOrigin(const YAML::Node& node, const Doc& from) {
  origins_.emplace_back(node, from.FileOf(node));
  if (node.IsMap())
    for (const auto& kv : node) {
      AddOrigin(kv.first, from);
      AddOrigin(kv.second, from);
    }
  if (node.IsSequence())
    for (const auto& item : node) AddOrigin(item, from);
}

const std::string& Doc::FileOf(const YAML::Node& node) const {
  for (const auto& [n, file] : origins_)
    if (n.is(node)) return file;
  return file_;
}

std::string Doc::FolderOf(const YAML::Node& node) const {
  for (const auto& [n, file] : origins_)
    if (n.is(node)) return std::filesystem::path(file).parent_path().string();
  return Folder();
}

void Doc::Fail(const YAML::Node& node, const std::string& message) const {
  for (const auto& [n, text] : overrides_)
    if (n.is(node)) throw ConfigError(Printable("--set " + text + ": " + message));
  const YAML::Mark mark = node.Mark();
  const std::string& file = FileOf(node);
  if (mark.is_null()) throw ConfigError(Printable(file + ": " + message));
  std::ostringstream os;
  os << file << ":" << (mark.line + 1) << ":" << (mark.column + 1) << ": " << message;
  throw ConfigError(Printable(os.str()));
}

void Doc::FailAt(const YAML::Mark& mark, const std::string& message) const {
  if (mark.is_null()) throw ConfigError(Printable(file_ + ": " + message));
  std::ostringstream os;
  os << file_ << ":" << (mark.line + 1) << ":" << (mark.column + 1) << ": " << message;
  throw ConfigError(Printable(os.str()));
}

MapReader::MapReader(const Doc& doc, const YAML::Node& node, std::string what,
                     std::vector<std::string> keys)
    : doc_(doc), node_(node), what_(std::move(what)), keys_(std::move(keys)) {
  if (!node_.IsMap()) doc_.Fail(node_, what_ + " must be a mapping of keys to values");
  // yaml-cpp keeps duplicate keys without a word: find them here.
  std::vector<std::pair<std::string, YAML::Mark>> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) doc_.Fail(kv.first, what_ + ": keys must be plain words");
    const std::string key = kv.first.Scalar();
    for (const auto& [k, mark] : seen)
      if (k == key)
        doc_.Fail(kv.first, "duplicate key '" + key + "' in " + what_ + " (first at line " +
                                std::to_string(mark.line + 1) + ")");
    seen.emplace_back(key, kv.first.Mark());
  }
  // Unknown keys, before any value is read (a typo is the likeliest cause of a missing key).
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (std::find(keys_.begin(), keys_.end(), key) != keys_.end()) continue;
    std::string best = ClosestName(key, keys_, 3);  // suggest only close matches
    // A valid key that begins with the word given (phase_lag -> phase_lag_deg: a unit left off).
    if (best.empty())
      for (const std::string& k : keys_)
        if (k.size() > key.size() && k.compare(0, key.size(), key) == 0) {
          best = k;
          break;
        }
    std::string msg = "unknown key '" + key + "' in " + what_;
    if (!best.empty()) {
      msg += " (did you mean '" + best + "'?)";
    } else {
      msg += "; valid keys:";
      for (const std::string& k : keys_) msg += " " + k;
    }
    doc_.Fail(Locate(kv), msg);
  }
}

YAML::Node MapReader::Locate(const YAML::const_iterator::value_type& kv) {
  // A key that an override created has no position; its value knows the override.
  return kv.first.Mark().is_null() ? kv.second : kv.first;
}

YAML::Node MapReader::Get(const std::string& key) {
  known_.insert(key);
  const YAML::Node& n = node_;
  for (const auto& kv : n)
    if (kv.first.Scalar() == key) return kv.second;
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node MapReader::Require(const std::string& key) {
  YAML::Node v = Get(key);
  if (!v.IsDefined()) doc_.Fail(node_, what_ + ": missing required key '" + key + "'");
  return v;
}

void MapReader::Done() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!known_.count(key))
      doc_.Fail(Locate(kv), "unknown key '" + key + "' in " + what_ + " here");
  }
}

double ReadNumber(const Doc& doc, const YAML::Node& node, const std::string& what, double lo,
                  double hi, bool open_lo, bool open_hi) {
  if (!node.IsScalar()) doc.Fail(node, what + " must be a number");
  // A quoted scalar is a string in YAML ("20"), even when its text reads as a number.
  if (node.Tag() == "!")
    doc.Fail(node, what + " must be a number, not the quoted string \"" + node.Scalar() +
                       "\" (write it without quotes)");
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    doc.Fail(node, what + " must be a number (got '" + node.Scalar() + "')");
  }
  if (!std::isfinite(v)) doc.Fail(node, what + " must be finite (got " + node.Scalar() + ")");
  const bool below = open_lo ? !(v > lo) : !(v >= lo);
  const bool above = open_hi ? !(v < hi) : !(v <= hi);
  if (below || above) {
    std::ostringstream os;
    os << what << " must be in " << (open_lo ? "(" : "[") << lo << ", " << hi
       << (open_hi ? ")" : "]") << " (got " << node.Scalar() << ")";
    doc.Fail(node, os.str());
  }
  return v;
}

int ReadInt(const Doc& doc, const YAML::Node& node, const std::string& what, int lo, int hi) {
  if (!node.IsScalar()) doc.Fail(node, what + " must be an integer");
  if (node.Tag() == "!")
    doc.Fail(node, what + " must be an integer, not the quoted string \"" + node.Scalar() +
                       "\" (write it without quotes)");
  long long v = 0;
  try {
    v = node.as<long long>();
  } catch (const YAML::Exception&) {
    doc.Fail(node, what + " must be an integer (got '" + node.Scalar() + "')");
  }
  if (v < lo || v > hi)
    doc.Fail(node, what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                       "] (got " + node.Scalar() + ")");
  return static_cast<int>(v);
}

std::int64_t ReadWholeNumber(const Doc& doc, const YAML::Node& node, const std::string& what,
                             std::int64_t lo, std::int64_t hi) {
  if (!node.IsScalar()) doc.Fail(node, what + " must be an integer");
  if (node.Tag() == "!")
    doc.Fail(node, what + " must be an integer, not the quoted string \"" + node.Scalar() +
                       "\" (write it without quotes)");
  auto out_of_range = [&] {
    doc.Fail(node, what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                       "] (got " + node.Scalar() + ")");
  };
  // An integer literal: exact.
  try {
    const long long v = node.as<long long>();
    if (v < lo || v > hi) out_of_range();
    return v;
  } catch (const YAML::Exception&) {
  }
  // Otherwise a number (1e9, 2.5): the range first, then the fraction.
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    doc.Fail(node, what + " must be an integer (got '" + node.Scalar() + "')");
  }
  if (!std::isfinite(v)) doc.Fail(node, what + " must be finite (got " + node.Scalar() + ")");
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) out_of_range();
  if (v != std::floor(v)) doc.Fail(node, what + " must be an integer (got " + node.Scalar() + ")");
  return static_cast<std::int64_t>(v);
}

bool ReadBool(const Doc& doc, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) doc.Fail(node, what + " must be true or false");
  if (node.Tag() == "!")
    doc.Fail(node, what + " must be true or false, not the quoted string \"" + node.Scalar() +
                       "\" (write it without quotes)");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    doc.Fail(node, what + " must be true or false (got '" + node.Scalar() + "')");
  }
}

std::string ReadString(const Doc& doc, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) doc.Fail(node, what + " must be a string");
  return node.Scalar();
}

int ReadChoice(const Doc& doc, const YAML::Node& node, const std::string& what,
               const std::vector<std::string>& choices) {
  const std::string s = ReadString(doc, node, what);
  for (size_t k = 0; k < choices.size(); ++k)
    if (s == choices[k]) return static_cast<int>(k);
  std::string msg = what + " must be one of";
  for (size_t k = 0; k < choices.size(); ++k) msg += (k ? ", " : " ") + choices[k];
  doc.Fail(node, msg + " (got '" + s + "')");
}

void RequireSequence(const Doc& doc, const YAML::Node& node, const std::string& what, int size) {
  if (!node.IsSequence()) doc.Fail(node, what + " must be a list");
  if (size >= 0 && static_cast<int>(node.size()) != size)
    doc.Fail(node, what + " must have " + std::to_string(size) + " entries (got " +
                       std::to_string(node.size()) + ")");
}

std::string Num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string Doc::Folder() const {
  if (text_) return "";
  return std::filesystem::path(file_).parent_path().string();
}

YAML::Node LoadYamlTree(const Doc& doc) {
  if (doc.text()) {
    try {
      YAML::Node root = YAML::Load(*doc.text());
      if (!root.IsDefined() || root.IsNull()) throw ConfigError(doc.file() + ": it is empty");
      return root;
    } catch (const YAML::ParserException& e) {
      doc.FailAt(e.mark, "YAML syntax error: " + e.msg);
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(doc.file(), ec))
    throw ConfigError(doc.file() + ": not a readable file (does it exist?)");
  std::ifstream in(doc.file());
  if (!in) throw ConfigError(doc.file() + ": cannot read the file");
  try {
    YAML::Node root = YAML::Load(in);
    if (!root.IsDefined() || root.IsNull())
      throw ConfigError(doc.file() + ":1:1: the file is empty");
    return root;
  } catch (const YAML::ParserException& e) {
    doc.FailAt(e.mark, "YAML syntax error: " + e.msg);
  }
}

std::pair<std::vector<std::string>, std::string> SplitOverride(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + text + ": expected KEY.PATH=VALUE, e.g. schedule.1.angle=45");
  std::vector<std::string> path;
  std::string key = text.substr(0, eq);
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    path.push_back(key.substr(start, dot - start));
    if (path.back().empty()) throw ConfigError("--set " + text + ": empty component in the key");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return {path, text.substr(eq + 1)};
}

void ApplyOverride(Doc& doc, YAML::Node root, const std::string& text,
                   const std::vector<std::string>& path, const std::string& value) {
  YAML::Node value_node;
  try {
    value_node = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + text + ": the value is not valid YAML: " + e.msg);
  }
  if (!value_node.IsDefined() || value_node.IsNull())
    throw ConfigError("--set " + text + ": the value is empty");
  YAML::Node cur = root;
  for (size_t k = 0; k < path.size(); ++k) {
    const std::string& comp = path[k];
    const bool last = k + 1 == path.size();
    if (cur.IsSequence()) {
      size_t idx = 0;
      try {
        size_t used = 0;
        idx = std::stoul(comp, &used);
        if (used != comp.size()) throw std::invalid_argument(comp);
      } catch (const std::exception&) {
        throw ConfigError("--set " + text + ": '" + comp + "' must be a list index (0, 1, ...)");
      }
      if (idx >= cur.size())
        throw ConfigError("--set " + text + ": index " + comp + " is past the end of a list of " +
                          std::to_string(cur.size()));
      if (last) {
        cur[idx] = value_node;
        doc.AddOverride(cur[idx], text);
        return;
      }
      cur.reset(cur[idx]);
    } else if (cur.IsMap()) {
      if (last) {
        cur[comp] = value_node;
        doc.AddOverride(cur[comp], text);
        return;
      }
      YAML::Node next = cur[comp];
      if (!next.IsDefined() || next.IsNull()) {
        // A key the file leaves out: created here, so its messages name the override.
        cur[comp] = YAML::Node(YAML::NodeType::Map);
        next = cur[comp];
        doc.AddOverride(next, text);
      }
      cur.reset(next);
    } else {
      throw ConfigError("--set " + text + ": '" + comp +
                        "' is below a single value, not a mapping");
    }
  }
}

}  // namespace fish::config::internal
