#include "scene/yaml_reader.hpp"

#include <filesystem>
#include <fstream>

namespace gsdem {

namespace {
// A copy of a node without the positions of its parse (--set values are parsed on their own: every
// line would be 1). Error messages then say the value came from --set.
YAML::Node without_marks(const YAML::Node& n) {
  if (n.IsScalar()) return YAML::Node(n.Scalar());
  YAML::Node out;
  if (n.IsSequence()) {
    out = YAML::Node(YAML::NodeType::Sequence);
    for (const auto& e : n) out.push_back(without_marks(e));
  } else if (n.IsMap()) {
    out = YAML::Node(YAML::NodeType::Map);
    for (const auto& kv : n) out[without_marks(kv.first)] = without_marks(kv.second);
  }
  return out;
}
}  // namespace

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set '" + assignment + "': expected key=value");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  YAML::Node value_node;
  try {
    value_node = without_marks(YAML::Load(value));
  } catch (const YAML::Exception& e) {
    throw SceneError("--set " + key + ": value '" + value + "' is not valid YAML");
  }
  // Walk with fresh handles: assigning to a yaml-cpp handle would rebind, not descend.
  std::vector<YAML::Node> chain{root};
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node cur = chain.back();
    if (cur.IsScalar())
      throw SceneError("--set " + key + ": " + (k ? "'" + parts[k - 1] + "'" : std::string("the scene")) + " is a value (" +
                       cur.Scalar() + "), not a section with keys");
    if (cur.IsSequence()) {
      size_t idx = 0;
      try {
        idx = std::stoul(parts[k]);
      } catch (...) {
        throw SceneError("--set " + key + ": '" + parts[k] + "' must be a list index");
      }
      if (idx >= cur.size()) throw SceneError("--set " + key + ": index " + parts[k] + " is past the end of the list");
      chain.push_back(cur[idx]);
    } else {
      chain.push_back(cur[parts[k]]);
    }
  }
  YAML::Node parent = chain.back();
  if (parent.IsScalar())
    throw SceneError("--set " + key + ": " + (parts.size() > 1 ? "'" + parts[parts.size() - 2] + "'" : std::string("the scene")) +
                     " is a value (" + parent.Scalar() + "), not a section with keys");
  if (parent.IsSequence()) {
    size_t idx = 0;
    try {
      idx = std::stoul(parts.back());
    } catch (...) {
      throw SceneError("--set " + key + ": '" + parts.back() + "' must be a list index");
    }
    if (idx >= parent.size()) throw SceneError("--set " + key + ": index past the end of the list");
    parent[idx] = value_node;
  } else {
    parent[parts.back()] = value_node;
  }
}

YAML::Node load_yaml_file(const std::string& path, const char* kind) {
  const std::string what = std::string(kind) + " '" + path + "'";
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw SceneError(what + (fs::is_directory(st) ? ": is a directory, not a file" : ": is not a regular file"));
  // A scene or study is a page of text; megabytes are a wrong file (yaml-cpp would take GBs for it).
  constexpr std::uintmax_t kMaxBytes = 1 << 20;
  if (fs::is_regular_file(st) && fs::file_size(path, ec) > kMaxBytes)
    throw SceneError(what + ": " + std::to_string(fs::file_size(path, ec)) + " bytes, more than the 1 MB a " + kind +
                     " file may be");
  std::ifstream in(path);
  if (!in) throw SceneError(what + ": cannot open file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw SceneError(what + " line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root || root.IsNull()) throw SceneError(what + ": empty file");
  return root;
}

}  // namespace gsdem
