#include "input/xml_markup.hpp"

#include <fstream>
#include <regex>

namespace gsdem {

std::string xml_markup_problem(const std::string& path) {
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

}  // namespace gsdem
