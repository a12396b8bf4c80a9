// What in a VTK XML file (a pattern's .vtp, a snapshot's .vtp or .pvtp index) VTK's parser would not
// survive, found before it reads: its parser recurses once per nesting level (a file nested 100000
// deep overflows the stack) and its readers take a NumberOf... attribute as a size to allocate.
// The GreenSand plugin's run reader checks a run's files with it too (it compiles this file in:
// pvplugins/GreenSand/VTK/CMakeLists.txt); it needs nothing but the standard library.
#pragma once
#include <string>

namespace gsdem {

// The deepest nesting a file may have: gsdem's and VTK's files nest 4 or 5 deep.
constexpr int kMaxXmlDepth = 64;

// What is wrong with the markup of PATH, naming the file, or empty; of a .pvtp index, also of each
// piece it names (a missing piece is named). Only the markup before the appended binary data (and
// within the first MB) is looked at.
std::string xml_markup_problem(const std::string& path);

}  // namespace gsdem
