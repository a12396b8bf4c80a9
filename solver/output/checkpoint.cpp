#include "output/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "scene/scene.hpp"
#include "step/state_archive.hpp"

namespace gsdem {

namespace fs = std::filesystem;

namespace {
constexpr char kMagic[8] = {'G', 'S', 'D', 'E', 'M', 'C', 'K', 'P'};
constexpr int kKept = 2;  // the newest, and the one before it in case the newest is damaged
const char* const kExtension = ".gsdc";

std::uint32_t crc32_of(const char* data, std::size_t size) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes at most 4 GB per call
  for (std::size_t done = 0; done < size;) {
    const uInt n = static_cast<uInt>(std::min<std::size_t>(size - done, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data + done), n);
    done += n;
  }
  return static_cast<std::uint32_t>(crc);
}

// Checkpoints of a run directory, newest (highest step) first.
std::vector<std::pair<long long, fs::path>> checkpoint_files(const fs::path& dir) {
  std::vector<std::pair<long long, fs::path>> found;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    // checkpoint_STEP.gsdc; the temporary .checkpoint_STEP.gsdc.tmp of a killed write is not one
    if (name.rfind("checkpoint_", 0) != 0 || e.path().extension() != kExtension) continue;
    try {
      found.emplace_back(std::stoll(name.substr(11)), e.path());
    } catch (const std::exception&) {
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  return found;
}

// Where a piece's checkpoints are: the run's checkpoints/, or a rank's directory in it.
fs::path checkpoint_dir(const std::string& run_dir, Piece piece) {
  const fs::path all = fs::path(run_dir) / "checkpoints";
  if (piece.count == 1) return all;
  return all / ("rank_" + std::to_string(piece.rank) + "_of_" + std::to_string(piece.count));
}

// A checkpoint's file name for its step.
std::string checkpoint_name(long long step) {
  std::ostringstream name;
  name << "checkpoint_" << std::setw(12) << std::setfill('0') << step << kExtension;
  return name.str();
}

// Refuses a checkpoint of another scene than the one given.
void check_scene(const Checkpoint& c, std::uint32_t checksum, const std::string& run_dir) {
  if (c.header.scene_checksum != checksum)
    throw CheckpointOfAnotherScene("checkpoint " + c.path + " is of another scene than the one given (scene checksum " +
                          std::to_string(c.header.scene_checksum) + ", the given scene's " + std::to_string(checksum) +
                          "): continue it with the scene and --set options it was started with (" + run_dir +
                          "/scene.yaml shows them resolved)");
}

void sync_fd(int fd, const std::string& what) {
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error("cannot sync " + what + ": " + why);
  }
}
}  // namespace

std::uint32_t scene_checksum(const Scene& s) {
  YAML::Node scene = YAML::Clone(s.resolved_yaml);
  if (scene["output"]) {
    for (const char* key : {"directory", "checkpoint_every_s", "catalyst", "catalyst_every_steps"})
      scene["output"].remove(key);
  }
  YAML::Emitter e;
  e << scene;
  return crc32_of(e.c_str(), e.size());
}

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot sync " + path + ": " + std::strerror(errno));
  sync_fd(fd, path);
  ::close(fd);
}

std::string write_checkpoint(const std::string& run_dir, const CheckpointHeader& h, const std::string& state,
                             Piece piece) {
  const fs::path dir = checkpoint_dir(run_dir, piece);
  fs::create_directories(dir);
  const std::string name = checkpoint_name(h.step);
  const fs::path target = dir / name, tmp = dir / ("." + name + ".tmp");

  StateWriter head_writer;
  head_writer(kMagic, h.version, h.threads, h.elements, h.scene_checksum, h.step, h.time_s,
              static_cast<std::uint64_t>(state.size()));
  const std::string& head = head_writer.bytes();
  uLong crc = crc32_of(head.data(), head.size());
  crc = crc32_combine(crc, crc32_of(state.data(), state.size()), static_cast<z_off_t>(state.size()));
  StateWriter tail_writer;
  tail_writer(static_cast<std::uint32_t>(crc));
  const std::string& tail = tail_writer.bytes();

  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + target.string() + ": " + std::strerror(errno));
  for (const std::string* part : {&head, &state, &tail}) {
    for (std::size_t done = 0; done < part->size();) {
      const ssize_t n = ::write(fd, part->data() + done, part->size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw std::runtime_error("cannot write " + target.string() + ": " + why + " (the earlier checkpoints are kept)");
      }
      done += static_cast<std::size_t>(n);
    }
  }
  try {
    sync_fd(fd, target.string());
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  ::close(fd);
  fs::rename(tmp, target);
  // The rename is on disk once the directory is synced.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    sync_fd(dfd, dir.string());
    ::close(dfd);
  }
  const auto files = checkpoint_files(dir);
  for (std::size_t k = kKept; k < files.size(); ++k) {
    std::error_code ignored;
    fs::remove(files[k].second, ignored);
  }
  return target.string();
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot read checkpoint " + path + ": " + std::strerror(errno));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto refuse = [&](const std::string& why) { return CheckpointError("checkpoint " + path + " " + why); };
  Checkpoint c;
  c.path = path;
  CheckpointHeader& h = c.header;
  constexpr std::size_t kHead = sizeof kMagic + 4 + 4 + 8 + 4 + 8 + 8 + 8;
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw refuse("is not a gsdem checkpoint");
  if (bytes.size() < kHead + 4) throw refuse("is cut short (" + std::to_string(bytes.size()) + " bytes)");
  StateReader head(bytes.data() + sizeof kMagic, kHead - sizeof kMagic);  // long enough: checked above
  head(h.version);
  if (h.version != kCheckpointVersion)
    throw refuse("is of format version " + std::to_string(h.version) + "; this gsdem reads version " +
                 std::to_string(kCheckpointVersion) + " (continue the run with the gsdem that wrote it)");
  std::uint64_t state_bytes = 0;
  head(h.threads, h.elements, h.scene_checksum, h.step, h.time_s, state_bytes);
  if (bytes.size() != kHead + state_bytes + 4)
    throw refuse("is cut short or too long (" + std::to_string(bytes.size()) + " bytes, its header says " +
                 std::to_string(kHead + state_bytes + 4) + ")");
  std::uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + kHead + state_bytes, sizeof stored);
  if (crc32_of(bytes.data(), kHead + state_bytes) != stored) throw refuse("is damaged (its checksum does not match)");
  // Whole, but with a header no run writes (a file made by hand, or by another program).
  if (!(h.step >= 0 && std::isfinite(h.time_s) && h.time_s >= 0 && h.threads >= 1))
    throw refuse("has a header no run writes (step " + std::to_string(h.step) + ", time " + std::to_string(h.time_s) +
                 " s, " + std::to_string(h.threads) + " threads)");
  // Its name says its step (checkpoint_STEP.gsdc, the order a restart tries them in).
  const std::string name = fs::path(path).filename().string();
  if (name.rfind("checkpoint_", 0) == 0 && name.find_first_not_of("0123456789", 11) == name.size() - 5 &&
      std::stoll(name.substr(11)) != h.step)
    throw refuse("is named for step " + name.substr(11, name.size() - 16) + " but holds step " + std::to_string(h.step));
  c.state = bytes.substr(kHead, state_bytes);
  return c;
}

bool has_checkpoint(const std::string& run_dir) {
  const fs::path all = fs::path(run_dir) / "checkpoints";
  if (!checkpoint_files(all).empty()) return true;
  std::error_code ec;  // a run on several ranks: its ranks' directories
  for (const auto& e : fs::directory_iterator(all, ec))
    if (e.is_directory() && !checkpoint_files(e.path()).empty()) return true;
  return false;
}

Checkpoint newest_checkpoint(const std::string& run_dir, std::uint32_t checksum, std::vector<std::string>& skipped,
                             Piece piece, long long at_most_step) {
  const fs::path dir = checkpoint_dir(run_dir, piece);
  const auto files = checkpoint_files(dir);
  if (files.empty())
    throw CheckpointError("run directory " + run_dir + " holds no checkpoint (" + (dir / "checkpoint_*.gsdc").string() +
                          ") to continue from");
  for (const auto& [step, path] : files) {
    if (at_most_step >= 0 && step > at_most_step) continue;
    Checkpoint c;
    try {
      c = read_checkpoint(path.string());
    } catch (const CheckpointError& e) {
      skipped.push_back(e.what());
      continue;
    }
    check_scene(c, checksum, run_dir);
    c.ranks = piece.count;
    return c;
  }
  std::string why;
  for (const std::string& s : skipped) why += "; " + s;
  throw CheckpointError("run directory " + run_dir + " holds no checkpoint that reads back whole" + why);
}

std::map<int, std::vector<long long>> checkpoint_steps(const std::string& run_dir) {
  std::map<int, std::vector<long long>> steps;
  const fs::path all = fs::path(run_dir) / "checkpoints";
  for (const auto& [step, path] : checkpoint_files(all)) steps[1].push_back(step);
  // A run on R ranks: rank_K_of_R for each K, and the steps all of them have.
  std::map<int, std::map<long long, int>> ranks_with_step;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(all, ec)) {
    const std::string name = e.path().filename().string();
    int rank = -1, count = 0, used = 0;
    if (!e.is_directory() || std::sscanf(name.c_str(), "rank_%d_of_%d%n", &rank, &count, &used) != 2 ||
        used != static_cast<int>(name.size()) || count < 2 || rank < 0 || rank >= count)
      continue;
    for (const auto& [step, path] : checkpoint_files(e.path())) ++ranks_with_step[count][step];
  }
  for (const auto& [count, with_step] : ranks_with_step)
    for (auto at = with_step.rbegin(); at != with_step.rend(); ++at)
      if (at->second == count) steps[count].push_back(at->first);
  for (auto at = steps.begin(); at != steps.end();) at = at->second.empty() ? steps.erase(at) : std::next(at);
  return steps;
}

Checkpoint read_checkpoint_of(const std::string& run_dir, Piece piece, long long step, std::uint32_t checksum) {
  Checkpoint c = read_checkpoint((checkpoint_dir(run_dir, piece) / checkpoint_name(step)).string());
  check_scene(c, checksum, run_dir);
  c.ranks = piece.count;
  return c;
}

}  // namespace gsdem
