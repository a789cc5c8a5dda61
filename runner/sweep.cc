#include "ooe/runner/sweep.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <iterator>
#include <set>
#include <sstream>
#include <thread>

#include "ooe/common/numbers.h"
#include "ooe/common/status.h"
#include "ooe/runner/plugin.h"
#include "ooe/runner/provenance.h"

namespace ooe::runner {
namespace fs = std::filesystem;
using scenarios::TrialSpec;

namespace {

Json keysOf(const std::vector<TrialSpec>& trials) {
  Json keys = Json::array();
  for (const auto& t : trials) keys.push_back(trialKey(t));
  return keys;
}

// The parts of a manifest that identify a sweep (not when or where it ran).
// A resolved scenario's YAML without its comments (they document the keys and change with ooe's
// wording, not with the experiment): parsed and emitted again.
std::string withoutComments(const std::string& yaml) {
  try {
    YAML::Emitter e;
    e << YAML::Load(yaml);
    return e.c_str();
  } catch (const YAML::Exception&) {
    return yaml;
  }
}

bool sameSweep(const Json& a, const Json& b) {
  for (const char* k : {"sweep", "grid"}) {
    if (!a.contains(k) || !b.contains(k) || a[k] != b[k]) return false;
  }
  if (!a.contains("scenarios") || !b.contains("scenarios")) return false;
  const Json& sa = a["scenarios"];
  const Json& sb = b["scenarios"];
  if (!sa.is_object() || !sb.is_object() || sa.size() != sb.size()) return sa == sb;
  for (auto it = sa.begin(); it != sa.end(); ++it) {
    if (!sb.contains(it.key())) return false;
    const Json& x = *it;
    const Json& y = sb[it.key()];
    if (x.is_string() && y.is_string()) {
      if (withoutComments(x.get<std::string>()) != withoutComments(y.get<std::string>()))
        return false;
    } else if (x != y) {
      return false;
    }
  }
  return true;
}

std::string formatDuration(double s) {
  if (s < 0) s = 0;
  const long total = static_cast<long>(s + 0.5);
  char buf[32];
  if (total >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", total / 3600, (total / 60) % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", total / 60, total % 60);
  }
  return buf;
}

bool isEmptyDir(const fs::path& p) {
  std::error_code ec;
  return !fs::exists(p, ec) || (fs::is_directory(p, ec) && fs::is_empty(p, ec));
}

void writeFailed(const TrialSpec& spec, const SweepPlan& plan, const std::string& dir,
                 const std::string& message, double wall_s) {
  static const Json kEmpty = Json::object();
  const auto it = plan.failed_skeleton.find(spec.scenarioKey());
  writeJsonAtomic(dir + "/trial.json",
                  failedTrialJson(spec, it == plan.failed_skeleton.end() ? kEmpty : it->second,
                                  message, wall_s));
}

// Body of a worker process: runs one trial, records exceptions, never returns.
[[noreturn]] void runChild(const TrialSpec& spec, const std::string& dir, const SweepPlan& plan,
                           const TrialFunction& trial, pid_t parent) {
  // Die with the sweep: a killed sweep must leave no orphan trial that finishes later.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(3);
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  int code = 0;
  try {
    try {
      trial(spec, dir);
      if (!trialComplete(dir + "/trial.json")) {
        writeFailed(spec, plan, dir, "the trial returned without writing trial.json", elapsed());
      }
    } catch (const std::exception& e) {
      writeFailed(spec, plan, dir, std::string("exception: ") + e.what(), elapsed());
    } catch (...) {
      writeFailed(spec, plan, dir, "unknown exception", elapsed());
    }
  } catch (...) {
    code = 4;  // Could not even record the failure; the parent will.
  }
  std::fflush(nullptr);
  ::_exit(code);
}

// Progress on stderr. On a terminal: one line rewritten in place (carriage return). Into a file or
// a pipe (a cluster job's log): one line per finished trial, as ctest prints, never a carriage
// return.
class Progress {
 public:
  enum class Mode { kOff, kLive, kLines };
  Progress(Mode mode, int total, int skipped, int jobs)
      : mode_(mode), total_(total), skipped_(skipped), t0_(clock::now()) {
    if (mode_ == Mode::kLines) {
      std::fprintf(stderr, "sweep: %d trials to run (%d of %d already complete), %d at once\n",
                   total_ - skipped_, skipped_, total_, jobs);
      std::fflush(stderr);
    }
  }
  // Live refresh (terminal only).
  void update(int done, int failed, int running, bool final = false) {
    if (mode_ != Mode::kLive) return;
    std::fprintf(stderr, "\r\033[Ksweep: %s", counts(done, failed, running).c_str());
    if (final) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }
  // A trial ended (counts already include it).
  void finished(const std::string& key, const std::string& status, double wall_s, int done,
                int failed, int running) {
    if (mode_ == Mode::kLive) {
      update(done, failed, running);
      return;
    }
    if (mode_ != Mode::kLines) return;
    std::fprintf(stderr, "sweep: %s %s (%.1f s); %s\n", key.c_str(), status.c_str(), wall_s,
                 counts(done, failed, running).c_str());
    std::fflush(stderr);
  }

 private:
  using clock = std::chrono::steady_clock;
  std::string counts(int done, int failed, int running) const {
    const double elapsed = std::chrono::duration<double>(clock::now() - t0_).count();
    const int remaining = total_ - skipped_ - done;
    std::string eta = "?";
    if (done > 0) eta = formatDuration(elapsed / done * remaining);
    char buf[256];
    std::snprintf(buf, sizeof(buf), "%d/%d done%s, %d failed, %d running, %s elapsed, ETA %s",
                  done + skipped_, total_,
                  skipped_ > 0 ? (" (" + std::to_string(skipped_) + " resumed)").c_str() : "",
                  failed, running, formatDuration(elapsed).c_str(), eta.c_str());
    return buf;
  }
  Mode mode_;
  int total_, skipped_;
  clock::time_point t0_;
};

}  // namespace

namespace {
// A whole decimal number filling `text` (environment variables of a job scheduler).
bool parseLong(const char* text, long* out) {
  char* end = nullptr;
  errno = 0;
  *out = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && errno == 0;
}
}  // namespace

ShardSpec shardFromSlurm(const std::function<const char*(const char*)>& env) {
  const auto number = [&](const char* name, bool required, long fallback) {
    const char* v = env(name);
    if (v == nullptr || *v == '\0') {
      if (required) {
        throw InputError(std::string("--shard auto: ") + name +
                         " is not set (run inside a Slurm job array: sbatch --array=...)");
      }
      return fallback;
    }
    long n = 0;
    if (!parseLong(v, &n))
      throw InputError(std::string("--shard auto: ") + name + "='" + v + "' is not an integer");
    return n;
  };
  const long id = number("SLURM_ARRAY_TASK_ID", true, 0);
  const long count = number("SLURM_ARRAY_TASK_COUNT", true, 0);
  const long min = number("SLURM_ARRAY_TASK_MIN", true, 0);
  const long step = number("SLURM_ARRAY_TASK_STEP", false, 1);
  if (count < 1 || step < 1 || id < min || (id - min) % step != 0 || (id - min) / step >= count) {
    throw InputError("--shard auto: task " + std::to_string(id) + " is not one of " +
                     std::to_string(count) + " tasks from " + std::to_string(min) +
                     " in steps of " + std::to_string(step));
  }
  ShardSpec s;
  s.index = static_cast<int>((id - min) / step) + 1;
  s.count = static_cast<int>(count);
  return s;
}

int defaultJobs() {
  long cpus = 0;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof(set), &set) == 0) cpus = CPU_COUNT(&set);
  if (cpus <= 0) cpus = ::sysconf(_SC_NPROCESSORS_ONLN);
  long n = 0;
  if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK");
      slurm != nullptr && parseLong(slurm, &n) && n > 0 && (cpus <= 0 || n < cpus))
    cpus = n;
  return static_cast<int>(std::max(1L, cpus));
}

int SweepReport::failed() const {
  const auto it = by_status.find("failed");
  return it == by_status.end() ? 0 : it->second;
}

ShardSpec parseShard(const std::string& text, const std::string& what) {
  ShardSpec s;
  const size_t slash = text.find('/');
  if (slash == std::string::npos ||
      !parseNumber(std::string_view(text).substr(0, slash), &s.index, nullptr) ||
      !parseNumber(std::string_view(text).substr(slash + 1), &s.count, nullptr)) {
    throw InputError(what + ": expected I/N (e.g. 2/8), got '" + text + "'");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    throw InputError(what + ": need 1 <= I <= N, got '" + text +
                     "' (in a Slurm job array of any base: --shard auto)");
  }
  return s;
}

std::vector<TrialSpec> shardTrials(const std::vector<TrialSpec>& grid, const ShardSpec& shard) {
  std::vector<TrialSpec> out;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (static_cast<int>(i % shard.count) == shard.index - 1) out.push_back(grid[i]);
  }
  return out;
}

std::string trialKey(const TrialSpec& spec) { return spec.key(); }

std::string trialDir(const std::string& out_dir, const TrialSpec& spec) {
  return out_dir + "/trials/" + trialKey(spec);
}

bool trialComplete(const std::string& path, std::string* status) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    const Json j = readJson(path);
    if (!j.is_object() || !j.contains("format") || !j.contains("status") ||
        !j["status"].is_string()) {
      return false;
    }
    if (status != nullptr) *status = j["status"].get<std::string>();
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

Json comparableTrialJson(const Json& trial) {
  Json j = trial;
  j.erase("timing");
  if (j.contains("provenance") && j["provenance"].is_object()) {
    for (const char* k : {"date_utc", "host", "cpu"}) j["provenance"].erase(k);
  }
  return j;
}

Json failedTrialJson(const TrialSpec& spec, const Json& skeleton, const std::string& message,
                     double wall_s) {
  Json j = Json::object();
  j["format"] = "ooe.trial/1";
  j["scenario"] = spec.scenario_name;
  j["scenario_path"] = spec.scenario_path;
  j["variant"] = spec.variant;
  j["planner"] = spec.planner;
  j["seed"] = spec.seed;
  j["status"] = "failed";
  j["message"] = message;
  for (const auto& [k, v] : skeleton.items()) {
    if (!j.contains(k) && k != "provenance" && k != "timing") j[k] = v;
  }
  j["provenance"] = provenanceJson();
  Json timing = Json::object();
  timing["wall_s"] = wall_s;
  j["timing"] = timing;
  return j;
}

namespace {
// One writer per results folder: an advisory lock (flock) on DIR/.ooe-lock, held while the sweep
// runs (its workers inherit it) and released by the kernel however the sweep ends. The file holds
// the holder's pid for the refusal message.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir) {
    const std::string path = dir + "/.ooe-lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
    if (fd_ < 0)
      throw OutputError(path + ": cannot open the folder's lock: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char buf[32] = {0};
      const ssize_t n = ::pread(fd_, buf, sizeof(buf) - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (err != EWOULDBLOCK) throw OutputError(path + ": cannot lock: " + std::strerror(err));
      std::string holder = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "?";
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      throw InputError(dir + ": another ooe (pid " + holder +
                       ") is writing this results folder; wait for it or choose another --out");
    }
    // Best effort: without the pid the lock still holds; only a refused writer's message lacks it.
    const std::string pid = std::to_string(::getpid()) + "\n";
    (void)(::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) >= 0);
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};
}  // namespace

void loadManifestPlugins(const std::string& out_dir) {
  const std::string path = out_dir + "/manifest.json";
  std::error_code ec;
  if (!fs::exists(path, ec) || !loadedPlugins().empty()) return;
  const Json manifest = readJson(path);
  const Json provenance = manifest.value("provenance", Json::object());
  if (!provenance.is_object() || !provenance.contains("plugins")) return;
  const Json& plugins = provenance["plugins"];
  if (!plugins.is_array()) throw InputError(path + ": provenance.plugins: expected a list");
  for (const Json& p : plugins) {
    const std::string lib = p.is_object() ? p.value("path", std::string()) : std::string();
    if (lib.empty()) throw InputError(path + ": provenance.plugins: an entry without a path");
    std::fprintf(stderr, "ooe sweep: resuming with plugin %s (from %s)\n", lib.c_str(),
                 path.c_str());
    try {
      loadPlugin(lib);
    } catch (const InputError& e) {
      throw InputError(path + ": the sweep was run with a plugin that does not load now (" +
                       e.what() + "); rebuild it there, or pass --plugin with its new path");
    }
  }
}

SweepReport runSweep(const SweepPlan& plan, const TrialFunction& trial,
                     const SweepOptions& options) {
  if (options.out_dir.empty()) throw InputError("--out: an output folder is required");
  if (options.jobs < 1) throw InputError("--jobs: must be >= 1");
  createDirectories(options.out_dir);
  const FolderLock lock(options.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  SweepReport report;
  report.grid = static_cast<int>(plan.grid.size());
  const std::vector<TrialSpec> mine = shardTrials(plan.grid, options.shard);
  report.in_shard = static_cast<int>(mine.size());

  // Manifest: identifies the sweep; a resumed run must be the same sweep.
  Json manifest = Json::object();
  manifest["format"] = "ooe.manifest/1";
  manifest["provenance"] = provenanceJson();
  manifest["sweep"] = plan.sweep;
  Json shard = Json::object();
  shard["index"] = options.shard.index;
  shard["count"] = options.shard.count;
  manifest["shard"] = shard;
  manifest["scenarios"] = plan.scenarios;
  manifest["grid"] = keysOf(plan.grid);
  manifest["trials"] = keysOf(mine);
  const std::string manifest_path = options.out_dir + "/manifest.json";
  std::error_code ec;
  const bool had_manifest = fs::exists(manifest_path, ec);
  if (had_manifest && !options.overwrite) {
    if (!options.resume) {
      throw InputError(options.out_dir +
                       ": already holds a sweep (manifest.json); pass --resume "
                       "to continue it or choose another --out");
    }
    const Json old = readJson(manifest_path);
    if (!sameSweep(old, manifest) || old.value("shard", Json()) != manifest["shard"]) {
      throw InputError(manifest_path + ": a different sweep (or shard) than " +
                       plan.sweep.value("source_path", std::string("this one")) +
                       "; resume needs the same sweep file, configs and shard");
    }
  } else if (!had_manifest && !options.resume && !options.overwrite &&
             !isEmptyDir(options.out_dir + "/trials")) {
    throw InputError(options.out_dir +
                     ": trials/ already holds results; pass --resume or choose "
                     "another --out");
  }
  if (!had_manifest || options.overwrite) writeJsonAtomic(manifest_path, manifest);

  std::deque<TrialSpec> queue;
  for (const auto& t : mine) {
    std::string status;
    if ((options.resume && !options.overwrite) &&
        trialComplete(trialDir(options.out_dir, t) + "/trial.json", &status) &&
        !(options.retry_failed && status == "failed")) {
      ++report.skipped;
      continue;
    }
    queue.push_back(t);
  }

  using Mode = Progress::Mode;
  const Mode mode = options.progress == 0 ? Mode::kOff
                    : ::isatty(2) != 0    ? Mode::kLive
                                          : Mode::kLines;
  Progress progress(mode, report.in_shard, report.skipped, options.jobs);
  struct Running {
    TrialSpec spec;
    std::string dir;
    std::chrono::steady_clock::time_point start;
  };
  std::map<pid_t, Running> running;
  int done = 0;
  const pid_t self = ::getpid();
  progress.update(0, 0, 0);
  auto last_refresh = std::chrono::steady_clock::now();

  while (!queue.empty() || !running.empty()) {
    while (!queue.empty() && static_cast<int>(running.size()) < options.jobs) {
      TrialSpec spec = queue.front();
      queue.pop_front();
      const std::string dir = trialDir(options.out_dir, spec);
      fs::remove_all(dir);  // A rerun starts clean (no half-written files of a killed run).
      createDirectories(dir);
      std::fflush(nullptr);  // Buffered output must not be written twice.
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) runChild(spec, dir, plan, trial, self);
      running[pid] = Running{spec, dir, std::chrono::steady_clock::now()};
    }
    int wstatus = 0;
    const pid_t pid = ::waitpid(-1, &wstatus, WNOHANG);
    if (pid < 0 && errno != EINTR) throw std::runtime_error("waitpid failed");
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (std::chrono::steady_clock::now() - last_refresh > std::chrono::seconds(1)) {
        progress.update(done, report.failed(), static_cast<int>(running.size()));
        last_refresh = std::chrono::steady_clock::now();
      }
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    std::string status;
    const std::string json_path = r.dir + "/trial.json";
    if (!trialComplete(json_path, &status)) {
      std::string why;
      if (WIFSIGNALED(wstatus)) {
        const int sig = WTERMSIG(wstatus);
        why = "worker killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
      } else {
        why = "worker exited with code " + std::to_string(WEXITSTATUS(wstatus)) +
              " without writing trial.json";
      }
      writeFailed(
          r.spec, plan, r.dir, why,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count());
      status = "failed";
    }
    ++report.by_status[status];
    ++report.ran;
    ++done;
    progress.finished(
        trialKey(r.spec), status,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count(), done,
        report.failed(), static_cast<int>(running.size()));
  }
  progress.update(done, report.failed(), 0, true);
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

namespace {
// The tree src as dst: files hard-linked where the file system allows (a 90-trial sweep is
// ~1.6 GB; ooe replaces files by rename, never in place, so a link cannot change behind a
// merge), copied elsewhere.
void linkOrCopyTree(const fs::path& src, const fs::path& dst, MergeReport* report) {
  createDirectories(dst.string());
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(src)) {
    const fs::path to = dst / fs::relative(e.path(), src);
    if (e.is_directory()) {
      createDirectories(to.string());
    } else {
      std::error_code ec;
      fs::create_hard_link(e.path(), to, ec);
      if (!ec) {
        ++report->files_linked;
      } else {
        fs::copy_file(e.path(), to, fs::copy_options::overwrite_existing, ec);
        if (ec)
          throw OutputError(to.string() + ": cannot copy from " + e.path().string() + ": " +
                            ec.message());
        ++report->files_copied;
      }
    }
  }
}
}  // namespace

MergeReport mergeSweeps(const std::string& out_dir, const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("merge: give at least one sweep folder to merge");
  createDirectories(out_dir);
  std::error_code ec;
  std::vector<Json> manifests;
  for (const auto& d : dirs) {
    if (fs::exists(out_dir, ec) && fs::exists(d, ec) && fs::equivalent(out_dir, d, ec)) {
      throw InputError("merge: the output folder " + out_dir + " is also an input");
    }
    manifests.push_back(readJson(d + "/manifest.json"));
    if (!sameSweep(manifests.front(), manifests.back())) {
      throw InputError(d + "/manifest.json: a different sweep than " + dirs.front() +
                       " (sweep, scenarios or grid differ)");
    }
  }
  const Json& ref = manifests.front();
  const std::string out_manifest = out_dir + "/manifest.json";
  Json merged_from = Json::array();
  if (fs::exists(out_manifest, ec)) {
    const Json old = readJson(out_manifest);
    if (!sameSweep(old, ref)) {
      throw InputError(out_manifest + ": the output folder holds a different sweep");
    }
    if (old.contains("merged_from")) merged_from = old["merged_from"];
  }

  MergeReport report;
  for (size_t i = 0; i < dirs.size(); ++i) {
    for (const auto& key_json : ref["grid"]) {
      const std::string key = key_json.get<std::string>();
      const std::string src = dirs[i] + "/trials/" + key;
      if (!trialComplete(src + "/trial.json")) continue;
      const std::string dst = out_dir + "/trials/" + key;
      if (trialComplete(dst + "/trial.json")) {
        if (comparableTrialJson(readJson(src + "/trial.json")) !=
            comparableTrialJson(readJson(dst + "/trial.json"))) {
          throw InputError("merge: trial " + key + " differs between " + src + " and " + dst);
        }
        ++report.identical_duplicates;
        continue;
      }
      const std::string tmp = dst + ".merge-tmp";
      fs::remove_all(tmp);
      fs::remove_all(dst);  // An incomplete leftover.
      createDirectories(fs::path(dst).parent_path().string());
      linkOrCopyTree(src, tmp, &report);
      fs::rename(tmp, dst);
      ++report.copied;
    }
    Json from = Json::object();
    from["dir"] = fs::absolute(dirs[i]).lexically_normal().string();
    from["shard"] = manifests[i].value("shard", Json());
    from["provenance"] = manifests[i].value("provenance", Json());
    merged_from.push_back(from);
  }

  Json trials = Json::array();
  for (const auto& key_json : ref["grid"]) {
    const std::string key = key_json.get<std::string>();
    if (trialComplete(out_dir + "/trials/" + key + "/trial.json")) {
      trials.push_back(key);
    } else {
      report.missing.push_back(key);
    }
  }
  Json manifest = Json::object();
  manifest["format"] = "ooe.manifest/1";
  manifest["provenance"] = provenanceJson();
  manifest["sweep"] = ref["sweep"];
  manifest["shard"] = nullptr;
  manifest["merged_from"] = merged_from;
  manifest["scenarios"] = ref["scenarios"];
  manifest["grid"] = ref["grid"];
  manifest["trials"] = trials;
  manifest["missing"] = report.missing;
  writeJsonAtomic(out_manifest, manifest);
  return report;
}

namespace {

// Trial keys (paths under trials/ of folders holding a complete trial.json), sorted.
std::vector<std::string> completeTrialKeys(const std::string& dir) {
  const fs::path root = fs::path(dir) / "trials";
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    throw InputError(dir + ": no trials/ folder (not a results folder)");
  std::vector<std::string> keys;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file() && e.path().filename() == "trial.json" &&
        trialComplete(e.path().string())) {
      keys.push_back(fs::relative(e.path().parent_path(), root).generic_string());
    }
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

// A CSV without its wall-clock column `time_ms` (planner_steps.csv: the time a planning step took
// on this host), so that two runs of one trial compare equal; other files as they are.
std::string withoutWallClock(const std::string& name, std::string text) {
  if (name.size() < 4 || name.compare(name.size() - 4, 4, ".csv") != 0) return text;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return text;
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  }
  const auto it = std::find(header.begin(), header.end(), "time_ms");
  if (it == header.end()) return text;
  const size_t col = static_cast<size_t>(it - header.begin());
  std::string out;
  do {
    std::istringstream cells(line);
    size_t i = 0;
    bool first = true;
    for (std::string c; std::getline(cells, c, ',');) {
      if (i++ == col) continue;
      out += (first ? "" : ",") + c;
      first = false;
    }
    out += "\n";
  } while (std::getline(in, line));
  return out;
}

// Files under a trial folder, relative, sorted.
std::vector<std::string> filesUnder(const fs::path& dir) {
  std::vector<std::string> out;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).generic_string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

DiffReport diffResults(const std::string& dir_a, const std::string& dir_b, bool results_only) {
  const auto comparable = [results_only](const Json& trial) {
    Json j = comparableTrialJson(trial);
    if (results_only)
      for (const char* k : {"config", "provenance", "scenario_path"}) j.erase(k);
    return j;
  };
  const std::vector<std::string> a = completeTrialKeys(dir_a), b = completeTrialKeys(dir_b);
  DiffReport r;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(r.only_a));
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(r.only_b));
  std::vector<std::string> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  for (const std::string& key : common) {
    const fs::path ta = fs::path(dir_a) / "trials" / key, tb = fs::path(dir_b) / "trials" / key;
    const size_t before = r.different.size();
    std::vector<std::string> fa = filesUnder(ta), fb = filesUnder(tb);
    std::vector<std::string> all;
    std::set_union(fa.begin(), fa.end(), fb.begin(), fb.end(), std::back_inserter(all));
    for (const std::string& f : all) {
      const bool in_a = std::binary_search(fa.begin(), fa.end(), f);
      const bool in_b = std::binary_search(fb.begin(), fb.end(), f);
      if (!in_a || !in_b) {
        r.different.push_back(key + ": " + f + " only in " + (in_a ? dir_a : dir_b));
      } else if (f == "trial.json") {
        if (comparable(readJson((ta / f).string())) != comparable(readJson((tb / f).string())))
          r.different.push_back(key + ": trial.json");
      } else if (withoutWallClock(f, readFile((ta / f).string())) !=
                 withoutWallClock(f, readFile((tb / f).string()))) {
        r.different.push_back(key + ": " + f);
      }
    }
    if (r.different.size() == before) ++r.same;
  }
  return r;
}

}  // namespace ooe::runner
