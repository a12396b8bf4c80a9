#include "catalyst_module.hpp"

#include <dlfcn.h>

#include <stdexcept>

namespace gsdem {

std::unique_ptr<RunObserver> open_catalyst(const std::vector<std::string>& scripts, int ask_every_steps, Piece piece) {
  // Found as gsdem's own libraries are (the program's run path: build/lib, or PREFIX/lib once
  // installed). RTLD_GLOBAL: the Python modules the scripts import (numpy's, ParaView's) take
  // Python's symbols from the process, not from libpython as a library of their own.
  static void* module = dlopen(kCatalystModule, RTLD_NOW | RTLD_GLOBAL);
  if (!module) {
    const char* why = dlerror();
    throw std::runtime_error(std::string("--catalyst: cannot load ParaView Catalyst (") + kCatalystModule +
                             "): " + (why ? why : "unknown reason"));
  }
  auto open = reinterpret_cast<CatalystOpen>(dlsym(module, kCatalystOpenSymbol));
  if (!open) throw std::runtime_error(std::string(kCatalystModule) + " has no " + kCatalystOpenSymbol);
  return std::unique_ptr<RunObserver>(open(scripts, ask_every_steps, piece));
}

}  // namespace gsdem
