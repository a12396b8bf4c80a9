// VTK's messages while gsdem reads or writes a file through it: kept, not printed (VTK's error
// blocks, with their pipeline dumps, would come before gsdem's one line and bury it); the first
// error, in a line, is there for gsdem's own message.
#pragma once
#include <string>

#include <vtkLogger.h>
#include <vtkSmartPointer.h>

class vtkOutputWindow;

namespace gsdem {

class KeptMessages;

// VTK's messages kept for as long as it lives, then printed as before.
class KeepingMessages {
 public:
  KeepingMessages();
  ~KeepingMessages();
  KeepingMessages(const KeepingMessages&) = delete;
  KeepingMessages& operator=(const KeepingMessages&) = delete;
  // What went wrong, from VTK's first error message (empty if none).
  std::string first_error() const;

 private:
  vtkSmartPointer<vtkOutputWindow> before_;
  vtkSmartPointer<KeptMessages> kept_;
  vtkLogger::Verbosity log_before_;
};

}  // namespace gsdem
