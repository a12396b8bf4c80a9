// The Catalyst adaptor as a module the program loads only when a run asks for it (--catalyst or
// output.catalyst): ParaView's Catalyst brings some 400 shared libraries, whose loading made every
// gsdem command (check, psd, study plan) take 0.4 s instead of 0.05 s.
//
// The module (libgsdem_catalyst.so, beside gsdem's other libraries) holds CatalystAdaptor
// (catalyst_adaptor.hpp) and exports gsdem_catalyst_open below; the program holds only this loader.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "output/piece.hpp"
#include "step/simulation.hpp"

namespace gsdem {

// The module's entry point: a new CatalystAdaptor (the caller owns it). Throws as its constructor does.
using CatalystOpen = RunObserver* (*)(const std::vector<std::string>& scripts, int ask_every_steps, Piece piece);
inline constexpr const char* kCatalystModule = "libgsdem_catalyst.so";
inline constexpr const char* kCatalystOpenSymbol = "gsdem_catalyst_open";

// Loads the module (once per process; it stays loaded) and opens the scripts' pipelines. Throws
// std::runtime_error naming the module and the loader's reason if it cannot be loaded.
std::unique_ptr<RunObserver> open_catalyst(const std::vector<std::string>& scripts, int ask_every_steps, Piece piece);

}  // namespace gsdem
