// This process's part of a run on several ranks: rank `rank` of `count`. Each rank writes its piece
// of the particles' snapshots (output_vtk.hpp) and its own checkpoints (checkpoint.hpp); a run in
// one process is the one piece of one.
#pragma once

namespace gsdem {

struct Piece {
  int rank = 0, count = 1;
};

}  // namespace gsdem
