// The error of a scene or study file that cannot be run: its message names the file, the line and
// the key.
#pragma once
#include <stdexcept>

namespace gsdem {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace gsdem
