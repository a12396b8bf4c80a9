#include "scene/yaml_reader.hpp"

#include <yaml-cpp/depthguard.h>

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
// yaml-cpp's reason for refusing a text, in the words of someone who writes scenes (its own
// are a parser's: "end of map not found", "illegal map value").
std::string plain_yaml_error(const std::string& msg) {
  static const std::pair<const char*, const char*> kPlain[] = {
      {YAML::ErrorMsg::END_OF_MAP_FLOW, "a '{' without its closing '}'"},
      {YAML::ErrorMsg::END_OF_MAP, "a mapping that does not end where it should (check the indentation)"},
      {YAML::ErrorMsg::END_OF_SEQ_FLOW, "a '[' without its closing ']'"},
      {YAML::ErrorMsg::END_OF_SEQ, "a list that does not end where it should (check the indentation)"},
      {YAML::ErrorMsg::MAP_VALUE, "a ':' where no value can begin (put a text holding ': ' in quotes)"},
      {YAML::ErrorMsg::MAP_KEY, "a key where none can be (check the indentation)"},
      {YAML::ErrorMsg::BLOCK_ENTRY, "a '- ' list entry where none can be (check the indentation)"},
      {YAML::ErrorMsg::FLOW_END, "a closing ']' or '}' without its opening one"},
      {YAML::ErrorMsg::INVALID_ESCAPE,
       "an unknown escape in a double-quoted text (write \\\\ for a backslash, or use single quotes):"},
      {YAML::ErrorMsg::EOF_IN_SCALAR, "a quoted text without its closing quote"},
      {YAML::ErrorMsg::DOC_IN_SCALAR, "'---' or '...' inside a text"},
      {YAML::ErrorMsg::CHAR_IN_SCALAR, "a character that cannot stand in a text here (put it in quotes)"},
      {YAML::ErrorMsg::UNKNOWN_TOKEN, "a character that cannot stand here (put the text in quotes)"},
      {YAML::ErrorMsg::TAB_IN_INDENTATION, "a tab in the indentation (indent with spaces)"},
      {YAML::ErrorMsg::ALIAS_NOT_FOUND, "a '*' with no name after it"},
      {YAML::ErrorMsg::ANCHOR_NOT_FOUND, "a '&' with no name after it"},
      {YAML::ErrorMsg::UNKNOWN_ANCHOR, "a '*name' with no '&name' before it"},
      {YAML::ErrorMsg::MULTIPLE_ANCHORS, "two '&' names on one value"},
      {YAML::ErrorMsg::MULTIPLE_TAGS, "two '!' tags on one value"},
      {YAML::ErrorMsg::CHAR_IN_BLOCK, "a character that cannot begin a '|' or '>' text block"},
  };
  for (const auto& [words, plain] : kPlain)
    if (msg.rfind(words, 0) == 0) {
      const std::string rest = msg.substr(std::string(words).size());  // the escape character, say
      return plain + (rest.empty() ? std::string() : " " + rest);
    }
  return "not valid YAML here";  // a rarer fault: said without the parser's words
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
    throw SceneError("--set " + key + ": value '" + MapReader::shown(value) + "' is not valid YAML: " +
                     plain_yaml_error(e.msg));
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
  } catch (const YAML::DeepRecursion& e) {
    throw SceneError(what + " line " + std::to_string(e.mark.line + 1) + ": nested " + std::to_string(e.depth()) +
                     " deep, deeper than a " + kind + " can be");
  } catch (const YAML::ParserException& e) {
    throw SceneError(what + " line " + std::to_string(e.mark.line + 1) + ": " + plain_yaml_error(e.msg));
  }
  if (!root || root.IsNull()) throw SceneError(what + ": empty file");
  return root;
}

}  // namespace gsdem
