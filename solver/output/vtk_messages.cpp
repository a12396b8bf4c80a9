#include "output/vtk_messages.hpp"

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

namespace gsdem {

namespace {
// VTK's text of an error is "ERROR: In FILE, line N\nCLASS (ADDRESS): what went wrong\n\n": the what.
std::string what_went_wrong(std::string text) {
  if (const auto line = text.find('\n'); line != std::string::npos) text = text.substr(line + 1);
  if (const auto what = text.find("): "); what != std::string::npos) text = text.substr(what + 3);
  text = text.substr(0, text.find('\n'));
  return text.empty() ? "an error in VTK" : text;
}
}  // namespace

class KeptMessages : public vtkOutputWindow {
 public:
  static KeptMessages* New();
  vtkTypeMacro(KeptMessages, vtkOutputWindow);
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override {
    if (first_error.empty() && text) first_error = what_went_wrong(text);
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  std::string first_error;
};
vtkStandardNewMacro(KeptMessages);

// VTK's error macros also write to its log, which prints to stderr: quiet meanwhile.
KeepingMessages::KeepingMessages()
    : before_(vtkOutputWindow::GetInstance()),
      kept_(vtkSmartPointer<KeptMessages>::New()),
      log_before_(vtkLogger::GetCurrentVerbosityCutoff()) {
  vtkOutputWindow::SetInstance(kept_);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

KeepingMessages::~KeepingMessages() {
  vtkLogger::SetStderrVerbosity(log_before_);
  vtkOutputWindow::SetInstance(before_);
}

std::string KeepingMessages::first_error() const { return kept_->first_error; }

}  // namespace gsdem
