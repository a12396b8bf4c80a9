#include "input/xml_markup.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

namespace gsdem {

namespace {
std::string one_file_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 20, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (const std::size_t appended = head.find("<AppendedData"); appended != std::string::npos) head.resize(appended);
  int depth = 0;
  for (std::size_t k = head.find('<'); k != std::string::npos; k = head.find('<', k + 1)) {
    const std::size_t close = head.find('>', k);
    if (close == std::string::npos) break;
    const char next = head[k + 1];
    if (next == '/') --depth;  // an end tag; <? ?>, <!-- --> and <tag/> open nothing
    else if (next != '?' && next != '!' && head[close - 1] != '/' && ++depth > kMaxXmlDepth)
      return path + ": XML elements nested more than " + std::to_string(kMaxXmlDepth) + " deep: damaged";
    k = close;
  }
  static const std::regex count(R"re(NumberOf[A-Za-z]+="([^"]*)")re");
  for (auto it = std::sregex_iterator(head.begin(), head.end(), count); it != std::sregex_iterator(); ++it) {
    const std::string v = (*it)[1];
    if (v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos)
      return path + ": " + it->str() + " is not a count: damaged";
  }
  return "";
}
}  // namespace

std::string xml_markup_problem(const std::string& path) {
  namespace fs = std::filesystem;
  std::string problem = one_file_problem(path);
  if (!problem.empty() || fs::path(path).extension() != ".pvtp") return problem;
  std::ifstream in(path);
  const std::string index((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::regex source(R"re(<Piece[^>]*\bSource="([^"]+)")re");
  for (auto it = std::sregex_iterator(index.begin(), index.end(), source); it != std::sregex_iterator() && problem.empty();
       ++it) {
    const fs::path piece = fs::path(path).parent_path() / std::string((*it)[1]);
    std::error_code ec;
    problem = fs::is_regular_file(piece, ec) ? one_file_problem(piece.string()) : piece.string() + ": no such piece";
  }
  return problem;
}

}  // namespace gsdem
