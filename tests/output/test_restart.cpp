// Continuing a run from its checkpoints (output/restart.hpp) in one process: the newest step of
// every rank count's checkpoints is taken, its own bit for bit. Continued on another rank count:
// tests/parallel/restart_other_ranks.py (mpi).
#include <catch2/catch.hpp>

#include <filesystem>

#include "output/restart.hpp"
#include "support.hpp"

using namespace gsdem;
namespace fs = std::filesystem;

namespace {
// A finished run of a short squeeze in DIR, with its checkpoints; its simulation at the end.
std::unique_ptr<Simulation> finished_run(const Scene& s) {
  fs::remove_all(s.output_dir);
  auto sim = std::make_unique<Simulation>(s);
  RunDirectory out(s.output_dir, *sim, true, false);
  sim->run(out);
  out.finish(*sim);
  return sim;
}

Scene short_squeeze(const std::string& dir) {
  Scene s = load_scene(test::example("tiny-squeeze.yaml"),
                       {"output.checkpoint_every_s=0.1", "phases.1.max_time_s=0.05", "phases.2.max_time_s=0.01"});
  set_output_directory(s, dir);
  return s;
}

// Whole checkpoints of a run on 2 ranks at `step` whose states no run wrote.
void two_ranks_checkpoints(const Scene& s, long long step) {
  CheckpointHeader h;
  h.threads = 1;
  h.scene_checksum = scene_checksum(s);
  h.step = step;
  h.time_s = 0.1;
  for (int r = 0; r < 2; ++r) write_checkpoint(s.output_dir, h, "not a state", Piece{r, 2});
}
}  // namespace

TEST_CASE("a run continued in one process goes on from its newest checkpoint, bit for bit", "[restart]") {
  const Scene s = short_squeeze("test_restart_one");
  const std::unique_ptr<Simulation> done = finished_run(s);
  const Continued run = continue_run(Communicator{}, s, nullptr, true);
  CHECK(run.sim->steps() == done->steps());
  CHECK(run.sim->time_s() == done->time_s());
  CHECK(run.sim->position().phase == s.phases.size());  // finished: nothing left to run
  CHECK(run.sim->particles().pos == done->particles().pos);
}

TEST_CASE("of every rank count's checkpoints the newest step is taken", "[restart]") {
  const Scene s = short_squeeze("test_restart_newest");
  const std::unique_ptr<Simulation> done = finished_run(s);
  // Older ones of another rank count are passed over.
  two_ranks_checkpoints(s, 10);
  CHECK(continue_run(Communicator{}, s, nullptr, true).sim->steps() == done->steps());
  // Newer ones are taken (the run was continued on 2 ranks later): these do not read back.
  two_ranks_checkpoints(s, done->steps() + 100);
  CHECK_THROWS_WITH(continue_run(Communicator{}, s, nullptr, true),
                    Catch::Contains("rank_0_of_2") && Catch::Contains("does not read back as a state of this scene"));
}

TEST_CASE("a run without checkpoints is not continued", "[restart]") {
  Scene s = short_squeeze("test_restart_none");
  fs::remove_all(s.output_dir);
  fs::create_directories(s.output_dir);
  CHECK_THROWS_WITH(continue_run(Communicator{}, s, nullptr, true), Catch::Contains("holds no checkpoint"));
}
