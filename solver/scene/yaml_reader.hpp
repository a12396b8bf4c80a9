// The YAML reading shared by scene and study files: a map read key by key with its unknown keys,
// repeated keys and bad values refused by name and line, `--set key=value` overrides, and the file
// itself.
#pragma once
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scene/scene_error.hpp"

namespace gsdem {

// Reads one YAML map, remembering which keys were used, so an unknown key (a typo) is an error that
// names it instead of a setting silently ignored. `path` is the map's dotted key in the file ("" for
// the top), `source` the file, `kind` what the file is ("scene", "study") for the messages.
//
// It also records what it read: every value get() and the checks built on it returned, defaults
// included, under its key, and the record of each section() and element() once that reader is done
// (check_all_used). The top reader's record is then the file fully resolved: the run's echo builds
// itself as the file is read. resolve() replaces a recorded value by what it came to mean (a path
// found beside the file, "auto" decided).
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, const std::string& source, const char* kind = "scene")
      : node_(node), path_(std::move(path)), source_(source), kind_(kind), record_(YAML::NodeType::Map) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) {
      const std::string what = node_.IsScalar() ? "'" + node_.Scalar() + "'" : "a list";
      fail(path_.empty() ? kind_ : path_, "must be a mapping of keys to values, got " + what);
    }
    // yaml-cpp keeps both entries of a repeated key and returns the first: a second setting would
    // be silently ignored.
    std::set<std::string> seen;
    if (node_ && node_.IsMap())
      for (const auto& kv : node_)
        if (!seen.insert(kv.first.Scalar()).second)
          fail_at(kv.first, key(kv.first.Scalar()), "given twice (first on line " +
                                                         std::to_string(node_[kv.first.Scalar()].Mark().line + 1) + ")");
  }

  // Fails at the deepest node of `key` (a dotted path, from this map or with its path in front)
  // that exists, so the message gives that key's own line.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const std::string rest = !path_.empty() && key.rfind(path_ + ".", 0) == 0 ? key.substr(path_.size() + 1) : key;
    std::vector<YAML::Node> chain{node_};  // fresh handles: assigning to a yaml-cpp handle would rebind
    std::stringstream parts(rest);
    for (std::string p; std::getline(parts, p, '.');) {
      if (!(chain.back() && chain.back().IsMap() && chain.back()[p])) break;
      chain.push_back(chain.back()[p]);
    }
    fail_at(chain.back(), key, what);
  }
  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& key, const std::string& what) const {
    std::ostringstream m;
    m << kind_ << " '" << source_ << "'";
    // A value given with --set has no line of the file (apply_override drops the marks of its
    // own one-line parse, which would all say line 1).
    if (n && n.Mark().line >= 0) m << " line " << n.Mark().line + 1;
    else if (n) m << " (--set)";
    m << ": " << key << ": " << what;
    throw SceneError(m.str());
  }

  std::string key(const std::string& name) const { return path_.empty() ? name : path_ + "." + name; }
  bool has(const std::string& name) const { return node_ && node_.IsMap() && node_[name]; }

  template <class T>
  T get(const std::string& name, T fallback) {
    used_.insert(name);
    T v = fallback;
    if (has(name)) {
      try {
        v = node_[name].as<T>();
      } catch (const YAML::Exception&) {
        fail(key(name), std::string("expected ") + type_name<T>() + ", got '" + scalar(name) + "'");
      }
      if constexpr (std::is_same_v<T, double>)
        if (!std::isfinite(v)) fail(key(name), "must be a finite number, got '" + scalar(name) + "'");
    }
    record_[name] = v;
    return v;
  }
  // A key without a default: read (and recorded) when given, else nothing.
  template <class T>
  std::optional<T> optional(const std::string& name) {
    used_.insert(name);
    if (!has(name)) return std::nullopt;
    return get<T>(name, T{});
  }

  double positive(const std::string& name, double fallback) {
    const double v = get<double>(name, fallback);
    if (!(v > 0)) fail(key(name), "must be positive, got " + num(v));
    return v;
  }
  double non_negative(const std::string& name, double fallback) {
    const double v = get<double>(name, fallback);
    if (!(v >= 0)) fail(key(name), "must not be negative, got " + num(v));
    return v;
  }
  // A list of three finite numbers ([x, y, z]) into out, which keeps its values when the key is
  // absent (required: an error then).
  void vec3(const std::string& name, double* out, bool required = false) {
    const YAML::Node v = child(name);
    if (v && !v.IsNull()) {
      if (!v.IsSequence() || v.size() != 3) fail(key(name), "must be a list of three numbers");
      try {
        for (int c = 0; c < 3; ++c) out[c] = v[c].as<double>();
      } catch (const YAML::Exception&) {
        fail(key(name), "must be a list of three numbers");
      }
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(out[c])) fail(key(name), "must be a list of three finite numbers");
    } else if (required) {
      fail(key(name), "required: [x, y, z] in m");
    }
    resolve(name, std::vector<double>(out, out + 3));
  }

  // The raw node of a key that is neither a value nor a section (a list the caller reads itself):
  // what it means goes into the record with resolve().
  YAML::Node child(const std::string& name) {
    used_.insert(name);
    return has(name) ? node_[name] : YAML::Node();
  }
  // The reader of the map under `name` (absent: an empty one, every key at its default), and of the
  // k-th map of the list under `name`; their records join this one's at their check_all_used().
  MapReader section(const std::string& name) {
    MapReader r(child(name), key(name), source_, kind_);
    r.parent_ = this;
    r.slot_ = name;
    return r;
  }
  MapReader element(const std::string& list, std::size_t k) {
    used_.insert(list);
    MapReader r(node_[list][k], key(list) + "." + std::to_string(k), source_, kind_);
    r.parent_ = this;
    r.slot_ = list;
    r.in_list_ = true;
    return r;
  }

  template <class T>
  void resolve(const std::string& name, const T& value) {
    record_[name] = value;
  }
  const YAML::Node& record() const { return record_; }

  // Every key was read (else: "unknown key", naming the known ones); the record joins the parent's.
  void check_all_used() {
    if (parent_) {
      if (in_list_) parent_->record_[slot_].push_back(record_);
      else parent_->record_[slot_] = record_;
    }
    if (!node_) return;
    for (const auto& kv : node_) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "(a key that is not a name)";
      if (!used_.count(k)) {
        std::string known;
        for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
        const std::string near = closest(k);
        fail(key(k), "unknown key (" + (near.empty() ? "" : "did you mean '" + near + "'? ") + "known here: " + known + ")");
      }
    }
  }

  // A value as a message shows it: whole up to 60 characters, else its start and its length.
  static std::string shown(const std::string& v) {
    return v.size() <= 60 ? v : v.substr(0, 40) + "... (" + std::to_string(v.size()) + " characters)";
  }
  static std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

 private:
  // The known key a typo most likely meant: at most a third of its letters (and at least one) off.
  std::string closest(const std::string& typo) const {
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(1, typo.size() / 3) + 1;
    for (const auto& k : used_) {
      // Levenshtein distance, one row at a time.
      std::vector<std::size_t> row(k.size() + 1);
      for (std::size_t j = 0; j <= k.size(); ++j) row[j] = j;
      for (std::size_t i = 1; i <= typo.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= k.size(); ++j) {
          const std::size_t up = row[j];
          row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (typo[i - 1] == k[j - 1] ? 0 : 1)});
          diagonal = up;
        }
      }
      if (row[k.size()] < best_distance) best_distance = row[k.size()], best = k;
    }
    return best;
  }
  std::string scalar(const std::string& name) const {
    const YAML::Node n = node_[name];
    if (n.IsScalar()) return shown(n.Scalar());
    return n.IsSequence() ? "a list" : "a mapping";
  }
  template <class T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, double>) return "a number";
    if constexpr (std::is_same_v<T, int> || std::is_same_v<T, unsigned>) return "an integer";
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    return "a string";
  }

  YAML::Node node_;
  std::string path_;
  std::string source_;
  const char* kind_;
  std::set<std::string> used_;
  YAML::Node record_;
  MapReader* parent_ = nullptr;  // a section's or element's reader: where its record goes
  std::string slot_;
  bool in_list_ = false;
};


// Applies "key.sub=value" (value parsed as YAML; list elements by index: phases.1.speed_m_per_s).
void apply_override(YAML::Node& root, const std::string& assignment);

// The YAML of a file; `kind` names it in the errors (cannot open, a syntax error's line, empty).
YAML::Node load_yaml_file(const std::string& path, const char* kind);

}  // namespace gsdem
