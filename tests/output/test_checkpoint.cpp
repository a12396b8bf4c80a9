// Checkpoint files: what is written reads back; the two newest are kept; a file that is not a
// checkpoint, of another format version, cut short or damaged is refused with its name, and the
// newest good one is found past it; a checkpoint of another scene is refused.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "output/checkpoint.hpp"
#include "support.hpp"

using namespace gsdem;
namespace fs = std::filesystem;

namespace {
std::string fresh_dir(const std::string& name) {
  fs::remove_all(name);
  fs::create_directories(name);
  return name;
}

CheckpointHeader header_at(long step) {
  CheckpointHeader h;
  h.threads = 2;
  h.elements = 942;
  h.scene_checksum = 0xC0FFEE;
  h.step = step;
  h.time_s = 1e-5 * step;
  return h;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}
}  // namespace

TEST_CASE("a checkpoint reads back as written; the two newest are kept", "[checkpoint]") {
  const std::string dir = fresh_dir("test_checkpoint_kept");
  std::vector<std::string> paths;
  for (long step : {100, 200, 300}) paths.push_back(write_checkpoint(dir, header_at(step), "state at " + std::to_string(step)));
  CHECK_FALSE(fs::exists(paths[0]));
  CHECK(fs::exists(paths[1]));
  const Checkpoint c = read_checkpoint(paths[2]);
  CHECK(c.header.version == kCheckpointVersion);
  CHECK(c.header.threads == 2);
  CHECK(c.header.elements == 942);
  CHECK(c.header.step == 300);
  CHECK(c.header.time_s == 1e-5 * 300);
  CHECK(c.state == "state at 300");
  // the magic, the header (version, threads, elements, scene, step, time, state bytes), the state,
  // the checksum: nothing else in the file
  CHECK(fs::file_size(paths[2]) == 8 + (4 + 4 + 8 + 4 + 8 + 8 + 8) + c.state.size() + 4);
  std::vector<std::string> skipped;
  CHECK(newest_checkpoint(dir, 0xC0FFEE, skipped).path == paths[2]);
  CHECK(skipped.empty());
  // No temporary file is left behind.
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "checkpoints"))
    CHECK(e.path().extension() == ".gsdc");
}

TEST_CASE("a damaged, cut-short, foreign or other-version file is refused, naming it", "[checkpoint]") {
  const std::string dir = fresh_dir("test_checkpoint_damaged");
  const std::string path = write_checkpoint(dir, header_at(10), std::string(1000, 'x'));
  const std::string good = read_bytes(path);
  std::string flipped = good;
  flipped[500] ^= 1;  // one bit of the state
  write_bytes(path, flipped);
  CHECK_THROWS_WITH(read_checkpoint(path), Catch::Contains(path) && Catch::Contains("damaged"));
  write_bytes(path, good.substr(0, good.size() - 10));
  CHECK_THROWS_WITH(read_checkpoint(path), Catch::Contains(path) && Catch::Contains("cut short"));
  write_bytes(path, "# resolved scene\nname: x\n");
  CHECK_THROWS_WITH(read_checkpoint(path), Catch::Contains(path) && Catch::Contains("not a gsdem checkpoint"));
  std::string other = good;
  other[8] = static_cast<char>(kCheckpointVersion + 1);  // the version is the first field after the magic
  write_bytes(path, other);
  CHECK_THROWS_WITH(read_checkpoint(path), Catch::Contains(path) && Catch::Contains("format version"));
  write_bytes(path, good);
  CHECK(read_checkpoint(path).state == std::string(1000, 'x'));
  // Whole, its checksum right, but a header no run writes.
  for (const auto& [step, time_s] : {std::pair<std::int64_t, double>{-5, 0.1}, {10, std::nan("")}, {10, -1.0}}) {
    CheckpointHeader h = header_at(10);
    h.step = step;
    h.time_s = time_s;
    const std::string forged = write_checkpoint(fresh_dir("test_checkpoint_damaged"), h, std::string(1000, 'x'));
    CHECK_THROWS_WITH(read_checkpoint(forged), Catch::Contains(forged) && Catch::Contains("a header no run writes"));
  }
}

TEST_CASE("the newest good checkpoint is found past a damaged newer one; another scene's is refused", "[checkpoint]") {
  const std::string dir = fresh_dir("test_checkpoint_newest");
  std::vector<std::string> skipped;
  CHECK_THROWS_WITH(newest_checkpoint(dir, 0xC0FFEE, skipped), Catch::Contains("holds no checkpoint"));
  const std::string older = write_checkpoint(dir, header_at(10), "older");
  const std::string newer = write_checkpoint(dir, header_at(20), "newer");
  // A write killed before its rename leaves a temporary file: not a checkpoint.
  write_bytes((fs::path(dir) / "checkpoints" / ".checkpoint_000000000030.gsdc.tmp").string(), "half");
  std::string bytes = read_bytes(newer);
  bytes[bytes.size() - 6] ^= 0x40;
  write_bytes(newer, bytes);
  const Checkpoint c = newest_checkpoint(dir, 0xC0FFEE, skipped);
  CHECK(c.path == older);
  CHECK(c.state == "older");
  REQUIRE(skipped.size() == 1);
  CHECK_THAT(skipped[0], Catch::Contains(newer) && Catch::Contains("damaged"));
  skipped.clear();
  CHECK_THROWS_WITH(newest_checkpoint(dir, 0xBAD, skipped), Catch::Contains(older) && Catch::Contains("another scene"));
  fs::remove(older);
  skipped.clear();
  CHECK_THROWS_WITH(newest_checkpoint(dir, 0xC0FFEE, skipped),
                    Catch::Contains("no checkpoint that reads back whole") && Catch::Contains(newer));
}

TEST_CASE("the scene checksum sees what the run computes, not where it writes", "[checkpoint]") {
  const std::string scene = test::example("tiny-squeeze.yaml");
  const std::uint32_t base = scene_checksum(load_scene(scene));
  CHECK(scene_checksum(load_scene(scene)) == base);
  Scene elsewhere = load_scene(scene, {"output.checkpoint_every_s=0.5"});
  set_output_directory(elsewhere, "somewhere/else");
  CHECK(scene_checksum(elsewhere) == base);
  CHECK(scene_checksum(load_scene(scene, {"seed=2"})) != base);
  CHECK(scene_checksum(load_scene(scene, {"output.every_s=0.01"})) != base);  // other snapshots
  CHECK(scene_checksum(load_scene(scene, {"material.friction=0.4"})) != base);
}

TEST_CASE("a run on several ranks keeps each rank's checkpoints apart", "[checkpoint]") {
  const std::string dir = fresh_dir("test_checkpoint_ranks");
  for (long step : {100, 200})
    for (int r = 0; r < 2; ++r) write_checkpoint(dir, header_at(step + r), "rank " + std::to_string(r), Piece{r, 2});
  CHECK(fs::exists(fs::path(dir) / "checkpoints" / "rank_1_of_2" / "checkpoint_000000000201.gsdc"));
  std::vector<std::string> skipped;
  const Checkpoint c = newest_checkpoint(dir, 0xC0FFEE, skipped, Piece{1, 2});
  CHECK(c.header.step == 201);
  CHECK(c.state == "rank 1");
  CHECK(c.ranks == 2);
  // The step the ranks agree on when one rank's newest will not do: the newest up to it.
  CHECK(newest_checkpoint(dir, 0xC0FFEE, skipped, Piece{1, 2}, 200).header.step == 101);
  CHECK_THROWS_WITH(newest_checkpoint(dir, 0xC0FFEE, skipped, Piece{0, 3}), Catch::Contains("holds no checkpoint"));
}

TEST_CASE("the steps each rank count's checkpoints hold, for a run continued on another", "[checkpoint]") {
  const std::string dir = fresh_dir("test_checkpoint_counts");
  for (long step : {100, 200})
    for (int r = 0; r < 2; ++r) write_checkpoint(dir, header_at(step), "rank " + std::to_string(r) + " at " + std::to_string(step), Piece{r, 2});
  // Rank 0 alone wrote step 300 (and so removed its step 100): of 2 ranks, only step 200 is whole.
  write_checkpoint(dir, header_at(300), "rank 0 alone", Piece{0, 2});
  write_checkpoint(dir, header_at(150), "one process");
  for (int r = 0; r < 3; ++r) write_checkpoint(dir, header_at(250), "of three", Piece{r, 3});
  fs::create_directories(fs::path(dir) / "checkpoints" / "rank_x_of_2");  // not a rank's
  const std::map<int, std::vector<long long>> steps = checkpoint_steps(dir);
  CHECK(steps == std::map<int, std::vector<long long>>{{1, {150}}, {2, {200}}, {3, {250}}});
  CHECK(checkpoint_steps(fresh_dir("test_checkpoint_none")).empty());

  const Checkpoint c = read_checkpoint_of(dir, Piece{1, 2}, 100, 0xC0FFEE);
  CHECK(c.state == "rank 1 at 100");
  CHECK(c.ranks == 2);
  CHECK(read_checkpoint_of(dir, Piece{}, 150, 0xC0FFEE).state == "one process");
  CHECK_THROWS_AS(read_checkpoint_of(dir, Piece{0, 3}, 250, 0xBAD), CheckpointOfAnotherScene);
  CHECK_THROWS_WITH(read_checkpoint_of(dir, Piece{1, 2}, 300, 0xC0FFEE), Catch::Contains("cannot read checkpoint"));
}
