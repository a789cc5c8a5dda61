#include "ooe/runner/sweep.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "ooe/common/status.h"
#include "ooe/runner/tests/temp_dir.h"

namespace ooe::runner {
namespace {
namespace fs = std::filesystem;
using scenarios::TrialSpec;

using testutil::TempDir;

SweepPlan makePlan(const std::vector<std::string>& planners, int seeds) {
  SweepPlan plan;
  for (const auto& p : planners) {
    for (int s = 1; s <= seeds; ++s) {
      plan.grid.push_back(TrialSpec{"/nowhere/toy.yaml", "toy", "", p, static_cast<uint64_t>(s)});
    }
  }
  plan.sweep["source_path"] = "/nowhere/toy_sweep.yaml";
  plan.sweep["planners"] = planners;
  plan.sweep["seeds"] = seeds;
  plan.scenarios["toy"] = "name: toy\n";
  Json skeleton = Json::object();
  skeleton["objects"] = Json::array({Json{{"id", "person_0"}}});
  skeleton["found"] = Json::array({Json{{"id", "person_0"}, {"time_s", nullptr}}});
  plan.failed_skeleton["toy"] = skeleton;
  return plan;
}

// A deterministic fake trial: its results depend only on the spec.
TrialOutcome fakeTrial(const TrialSpec& spec, const std::string& dir) {
  std::ofstream(dir + "/trajectory.csv") << "time_s,x\n0," << spec.seed << "\n";
  Json j = Json::object();
  j["format"] = "ooe.trial/1";
  j["scenario"] = spec.scenario_name;
  j["planner"] = spec.planner;
  j["seed"] = spec.seed;
  j["status"] = "completed";
  j["value"] = static_cast<double>(spec.seed) / 3.0;
  j["timing"] = Json{{"wall_s", static_cast<double>(::getpid())}};  // Differs between runs.
  writeJsonAtomic(dir + "/trial.json", j);
  return {};
}

// Runs the sweep in a forked child, a sweep process the test can signal; returns its pid (< 0 when
// fork failed).
pid_t sweepInChild(const SweepPlan& plan, const TrialFunction& trial, const SweepOptions& opt) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    runSweep(plan, trial, opt);
    ::_exit(0);
  }
  return pid;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Sweep, ParseShardAndPartition) {
  EXPECT_EQ(parseShard("2/3"), (ShardSpec{2, 3}));
  for (const char* bad : {"0/3", "4/3", "a/b", "1/", "/3", "1/3x", "13"}) {
    EXPECT_THROW(parseShard(bad), InputError) << bad;
  }
  const SweepPlan plan = makePlan({"a", "b"}, 5);
  std::multiset<std::string> all;
  for (int i = 1; i <= 3; ++i) {
    const auto part = shardTrials(plan.grid, {i, 3});
    EXPECT_GE(part.size(), 3u);  // 10 trials over 3 shards: 4, 3, 3.
    for (const auto& t : part) all.insert(trialKey(t));
  }
  ASSERT_EQ(all.size(), plan.grid.size());
  for (const auto& t : plan.grid) EXPECT_EQ(all.count(trialKey(t)), 1u);
}

// --shard auto: the task's position in its array, whatever the base and step.
TEST(Sweep, ShardFromSlurmArraysOfAnyBase) {
  std::map<std::string, std::string> vars;
  const auto env = [&](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
  vars = {{"SLURM_ARRAY_TASK_ID", "0"},
          {"SLURM_ARRAY_TASK_COUNT", "2"},
          {"SLURM_ARRAY_TASK_MIN", "0"},
          {"SLURM_ARRAY_TASK_MAX", "1"}};
  EXPECT_EQ(shardFromSlurm(env), (ShardSpec{1, 2}));  // --array=0-1, task 0.
  vars["SLURM_ARRAY_TASK_ID"] = "1";
  EXPECT_EQ(shardFromSlurm(env), (ShardSpec{2, 2}));
  vars = {
      {"SLURM_ARRAY_TASK_ID", "8"}, {"SLURM_ARRAY_TASK_COUNT", "8"}, {"SLURM_ARRAY_TASK_MIN", "1"}};
  EXPECT_EQ(shardFromSlurm(env), (ShardSpec{8, 8}));  // --array=1-8, the last task.
  vars = {{"SLURM_ARRAY_TASK_ID", "14"},
          {"SLURM_ARRAY_TASK_COUNT", "4"},
          {"SLURM_ARRAY_TASK_MIN", "10"},
          {"SLURM_ARRAY_TASK_STEP", "2"}};
  EXPECT_EQ(shardFromSlurm(env), (ShardSpec{3, 4}));  // --array=10-16:2 = 10, 12, 14, 16.
  vars["SLURM_ARRAY_TASK_ID"] = "13";                 // Not on the step.
  EXPECT_THROW(shardFromSlurm(env), InputError);
  vars.erase("SLURM_ARRAY_TASK_COUNT");
  try {
    shardFromSlurm(env);
    FAIL() << "no SLURM_ARRAY_TASK_COUNT passed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("SLURM_ARRAY_TASK_COUNT is not set"), std::string::npos);
  }
  vars["SLURM_ARRAY_TASK_COUNT"] = "four";
  EXPECT_THROW(shardFromSlurm(env), InputError);
}

// ooe diff: a config in another layout differs as a file, not as a result (--results-only);
// a changed result differs either way.
TEST(Sweep, DiffResultsOnlyIgnoresConfigAndProvenance) {
  TempDir tmp("ooe_sweep_test");
  const auto trial = [&](const std::string& dir, const std::string& config_key, int found) {
    writeFileAtomic(tmp / (dir + "/trials/s/ours/1/trial.json"),
                    "{\"format\": \"ooe.trial/1\", \"status\": \"completed\", \"found\": " +
                        std::to_string(found) + ", \"config\": {\"planner\": {\"" + config_key +
                        "\": 1}}, \"provenance\": {\"git\": \"" + dir + "\"}}\n");
    writeFileAtomic(tmp / (dir + "/trials/s/ours/1/trajectory.csv"), "t,x\n0,1\n");
  };
  trial("a", "object_gain_factor", 4);
  trial("b", "ours", 4);
  trial("c", "ours", 3);
  const std::string a = tmp / "a", b = tmp / "b", c = tmp / "c";
  EXPECT_FALSE(diffResults(a, b).identical());
  EXPECT_TRUE(diffResults(a, b, true).identical());
  EXPECT_EQ(diffResults(a, b, true).same, 1);
  const DiffReport r = diffResults(a, c, true);
  ASSERT_EQ(r.different.size(), 1u);
  EXPECT_EQ(r.different[0], "s/ours/1: trial.json");
}

TEST(Sweep, AtomicWriteLeavesOnlyTheFile) {
  TempDir tmp("ooe_sweep_test");
  writeFileAtomic(tmp / "sub/x.txt", "hello");
  writeFileAtomic(tmp / "sub/x.txt", "world");
  EXPECT_EQ(readAll(tmp / "sub/x.txt"), "world");
  int files = 0;
  for (const auto& e : fs::directory_iterator(tmp / "sub")) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(Sweep, ThrowingAndCrashingTrialsAreRecordedAsFailed) {
  TempDir tmp("ooe_sweep_test");
  const SweepPlan plan = makePlan({"ours", "aeos"}, 4);
  const TrialFunction fn = [](const TrialSpec& spec, const std::string& dir) {
    if (spec.seed == 2) throw std::runtime_error("boom in seed 2");
    if (spec.seed == 3) std::abort();
    return fakeTrial(spec, dir);
  };
  SweepOptions opt;
  opt.out_dir = tmp.str();
  opt.jobs = 2;
  opt.progress = 0;
  const SweepReport rep = runSweep(plan, fn, opt);
  EXPECT_EQ(rep.ran, 8);
  EXPECT_EQ(rep.failed(), 4);
  EXPECT_EQ(rep.by_status.at("completed"), 4);
  for (const auto& t : plan.grid) {
    std::string status;
    const std::string path = trialDir(tmp.str(), t) + "/trial.json";
    ASSERT_TRUE(trialComplete(path, &status)) << path;
    const Json j = readJson(path);
    EXPECT_EQ(j["planner"], t.planner);
    EXPECT_EQ(j["seed"], t.seed);
    if (t.seed == 2 || t.seed == 3) {
      EXPECT_EQ(status, "failed");
      const std::string msg = j["message"];
      EXPECT_NE(msg.find(t.seed == 2 ? "boom in seed 2" : "signal 6"), std::string::npos) << msg;
      EXPECT_TRUE(j.contains("objects"));  // From the skeleton: analysis can count it.
      EXPECT_TRUE(j["found"][0]["time_s"].is_null());
      EXPECT_TRUE(j["timing"].contains("wall_s"));
    } else {
      EXPECT_EQ(status, "completed");
    }
  }
  const Json manifest = readJson(tmp / "manifest.json");
  EXPECT_EQ(manifest["format"], "ooe.manifest/1");
  EXPECT_EQ(manifest["grid"].size(), 8u);
  EXPECT_EQ(manifest["scenarios"]["toy"], "name: toy\n");
  EXPECT_FALSE(manifest["provenance"]["git_hash"].get<std::string>().empty());
}

// Into a file (a cluster job's log): one line per finished trial with the counts, no carriage
// returns; off with progress = 0.
TEST(Sweep, ProgressIntoAFileIsOneLinePerFinishedTrial) {
  TempDir tmp("ooe_sweep_test");
  const SweepPlan plan = makePlan({"ours", "aeos"}, 2);
  SweepOptions opt;
  opt.out_dir = tmp.str();
  opt.jobs = 2;
  ::testing::internal::CaptureStderr();
  runSweep(plan, fakeTrial, opt);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find('\r'), std::string::npos) << err;
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u) << err;  // A header, then one per trial.
  EXPECT_NE(lines[0].find("4 trials to run"), std::string::npos) << lines[0];
  std::set<std::string> keys;
  for (size_t i = 1; i < lines.size(); ++i) {
    EXPECT_NE(lines[i].find(" completed ("), std::string::npos) << lines[i];
    EXPECT_NE(lines[i].find(std::to_string(i) + "/4 done, 0 failed"), std::string::npos)
        << lines[i];
    EXPECT_NE(lines[i].find("ETA"), std::string::npos) << lines[i];
    keys.insert(lines[i].substr(0, lines[i].find(" completed")));
  }
  EXPECT_EQ(keys.size(), 4u);  // Each trial named once.

  TempDir quiet("ooe_sweep_test");
  opt.out_dir = quiet.str();
  opt.progress = 0;
  ::testing::internal::CaptureStderr();
  runSweep(plan, fakeTrial, opt);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

// --jobs by default: the CPUs this process may run on, capped by SLURM_CPUS_PER_TASK.
TEST(Sweep, DefaultJobsFollowTheAffinityMaskAndSlurm) {
  cpu_set_t all;
  ASSERT_EQ(::sched_getaffinity(0, sizeof(all), &all), 0);
  const char* slurm_was = std::getenv("SLURM_CPUS_PER_TASK");
  const std::string slurm_saved = slurm_was ? slurm_was : "";
  ::unsetenv("SLURM_CPUS_PER_TASK");
  EXPECT_EQ(defaultJobs(), CPU_COUNT(&all));
  int first = 0;
  while (!CPU_ISSET(first, &all)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(::sched_setaffinity(0, sizeof(one), &one), 0);
  EXPECT_EQ(defaultJobs(), 1);  // As under taskset -c N on a many-core node.
  ASSERT_EQ(::sched_setaffinity(0, sizeof(all), &all), 0);
  ::setenv("SLURM_CPUS_PER_TASK", "1", 1);
  EXPECT_EQ(defaultJobs(), 1);
  ::setenv("SLURM_CPUS_PER_TASK", "100000", 1);  // Never more than the mask allows.
  EXPECT_EQ(defaultJobs(), CPU_COUNT(&all));
  ::setenv("SLURM_CPUS_PER_TASK", "two", 1);  // Not a number: ignored.
  EXPECT_EQ(defaultJobs(), CPU_COUNT(&all));
  if (slurm_was)
    ::setenv("SLURM_CPUS_PER_TASK", slurm_saved.c_str(), 1);
  else
    ::unsetenv("SLURM_CPUS_PER_TASK");
}

TEST(Sweep, ResumeSkipsCompleteTrialsAndRefusesAnotherSweep) {
  TempDir tmp("ooe_sweep_test");
  const SweepPlan plan = makePlan({"ours"}, 3);
  SweepOptions opt;
  opt.out_dir = tmp.str();
  opt.progress = 0;
  EXPECT_EQ(runSweep(plan, fakeTrial, opt).ran, 3);
  EXPECT_THROW(runSweep(plan, fakeTrial, opt), InputError);  // No --resume: refuse, lose nothing.
  opt.resume = true;
  // Make one trial incomplete: a resumed sweep reruns exactly that one.
  fs::remove(trialDir(tmp.str(), plan.grid[1]) + "/trial.json");
  const SweepReport rep = runSweep(plan, fakeTrial, opt);
  EXPECT_EQ(rep.skipped, 2);
  EXPECT_EQ(rep.ran, 1);
  EXPECT_TRUE(trialComplete(trialDir(tmp.str(), plan.grid[1]) + "/trial.json"));
  // Another sweep in the same folder is refused.
  EXPECT_THROW(runSweep(makePlan({"ours"}, 4), fakeTrial, opt), InputError);
  opt.shard = {1, 2};
  EXPECT_THROW(runSweep(plan, fakeTrial, opt), InputError);
}

// kill -9, kill -TERM and Ctrl-C (SIGINT) of a sweep: its workers die with it (the shell sees
// 137 / 143 / 130), every completed trial is kept, and --resume runs each of the rest once.
void killAndResume(int signal) {
  TempDir tmp("ooe_sweep_test");
  const SweepPlan plan = makePlan({"ours", "aeos"}, 6);
  const std::string log1 = tmp / "log1.txt", log2 = tmp / "log2.txt";
  const std::string out = tmp / "out";
  // Each run of a trial appends its key to the log, then takes a while.
  const auto slowTrial = [](const std::string& log) {
    return [log](const TrialSpec& spec, const std::string& dir) {
      const std::string line = trialKey(spec) + "\n";
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      EXPECT_EQ(::write(fd, line.data(), line.size()), static_cast<ssize_t>(line.size()));
      ::close(fd);
      std::this_thread::sleep_for(std::chrono::milliseconds(150));
      return fakeTrial(spec, dir);
    };
  };
  SweepOptions opt;
  opt.out_dir = out;
  opt.jobs = 2;
  opt.progress = 0;
  const pid_t sweeper = sweepInChild(plan, slowTrial(log1), opt);
  ASSERT_GE(sweeper, 0);
  const auto countComplete = [&] {
    int n = 0;
    for (const auto& t : plan.grid) n += trialComplete(trialDir(out, t) + "/trial.json");
    return n;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (countComplete() < 4 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(::kill(sweeper, signal), 0);
  int ws = 0;
  ASSERT_EQ(::waitpid(sweeper, &ws, 0), sweeper);
  ASSERT_TRUE(WIFSIGNALED(ws));
  EXPECT_EQ(WTERMSIG(ws), signal);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // Workers die with the sweep.
  std::map<std::string, std::string> before;
  for (const auto& t : plan.grid) {
    const std::string p = trialDir(out, t) + "/trial.json";
    if (trialComplete(p)) before[trialKey(t)] = readAll(p);
  }
  ASSERT_GE(before.size(), 4u);
  ASSERT_LT(before.size(), plan.grid.size()) << "the sweep finished before it was killed";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(countComplete(), static_cast<int>(before.size())) << "an orphan worker kept running";

  opt.resume = true;
  const SweepReport rep = runSweep(plan, slowTrial(log2), opt);
  EXPECT_EQ(rep.skipped, static_cast<int>(before.size()));
  EXPECT_EQ(rep.ran + rep.skipped, static_cast<int>(plan.grid.size()));
  std::multiset<std::string> rerun;
  std::ifstream in(log2);
  for (std::string line; std::getline(in, line);) rerun.insert(line);
  for (const auto& t : plan.grid) {
    const std::string key = trialKey(t);
    const std::string p = trialDir(out, t) + "/trial.json";
    ASSERT_TRUE(trialComplete(p)) << key;
    if (before.count(key)) {
      EXPECT_EQ(rerun.count(key), 0u) << key << " ran again";
      EXPECT_EQ(readAll(p), before[key]) << key << " was rewritten";
    } else {
      EXPECT_EQ(rerun.count(key), 1u) << key;
    }
  }
  EXPECT_EQ(rerun.size(), plan.grid.size() - before.size());
}

TEST(Sweep, KilledSweepResumesWithEveryTrialExactlyOnce) { killAndResume(SIGKILL); }
TEST(Sweep, TerminatedSweepResumesWithEveryTrialExactlyOnce) { killAndResume(SIGTERM); }
TEST(Sweep, InterruptedSweepResumesWithEveryTrialExactlyOnce) { killAndResume(SIGINT); }

// One writer per results folder: a second sweep into a folder being written is refused at once,
// naming the writer's pid; once that sweep is gone (even by kill -9) the folder can be resumed.
TEST(Sweep, SecondWriterOfAFolderIsRefusedWithTheHoldersPid) {
  TempDir tmp("ooe_sweep_test");
  const SweepPlan plan = makePlan({"ours"}, 4);
  const std::string out = tmp / "out", log = tmp / "log.txt";
  SweepOptions opt;
  opt.out_dir = out;
  opt.jobs = 1;
  opt.progress = 0;
  const pid_t sweeper = sweepInChild(
      plan,
      [&](const TrialSpec& spec, const std::string& dir) {
        std::ofstream(log, std::ios::app) << trialKey(spec) << "\n";
        std::this_thread::sleep_for(std::chrono::milliseconds(2000));
        return fakeTrial(spec, dir);
      },
      opt);
  ASSERT_GE(sweeper, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(log) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(log)) << "the first sweep never started a trial";
  opt.resume = true;
  try {
    runSweep(plan, fakeTrial, opt);
    FAIL() << "a second writer was let in";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another ooe (pid " + std::to_string(sweeper) + ")"),
              std::string::npos)
        << e.what();
  }
  ASSERT_EQ(::kill(sweeper, SIGKILL), 0);
  int ws = 0;
  ASSERT_EQ(::waitpid(sweeper, &ws, 0), sweeper);
  // Its worker dies with it (a parent-death signal): then the lock is free.
  SweepReport rep;
  for (int attempt = 0;; ++attempt) {
    try {
      rep = runSweep(plan, fakeTrial, opt);
      break;
    } catch (const InputError&) {
      ASSERT_LT(attempt, 100) << "the lock outlived the killed sweep";
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  EXPECT_EQ(rep.ran + rep.skipped, 4);
}

// Resume compares the resolved scenarios by value: comments (they document keys and change with
// ooe's wording) do not make a sweep another one; a changed value does.
TEST(Sweep, ResumeIgnoresCommentsInResolvedScenariosNotValues) {
  TempDir tmp("ooe_sweep_test");
  SweepPlan plan = makePlan({"ours"}, 2);
  plan.scenarios["toy"] = "name: toy  # the scenario's name\nmission_s: 60.0  # [s]\n";
  SweepOptions opt;
  opt.out_dir = tmp.str();
  opt.progress = 0;
  runSweep(plan, fakeTrial, opt);
  opt.resume = true;
  plan.scenarios["toy"] = "name: toy  # reworded\nmission_s: 60.0  # mission length [s], > 0\n";
  EXPECT_EQ(runSweep(plan, fakeTrial, opt).skipped, 2);
  plan.scenarios["toy"] = "name: toy\nmission_s: 90.0\n";
  EXPECT_THROW(runSweep(plan, fakeTrial, opt), InputError);
}

TEST(Sweep, ShardsMergedEqualTheUnshardedSweep) {
  TempDir tmp("ooe_sweep_test");
  const SweepPlan plan = makePlan({"ours", "aeos", "volumetric"}, 3);
  SweepOptions opt;
  opt.progress = 0;
  opt.jobs = 2;
  opt.out_dir = tmp / "all";
  runSweep(plan, fakeTrial, opt);
  std::vector<std::string> shard_dirs;
  size_t sum = 0;
  for (int i = 1; i <= 3; ++i) {
    opt.out_dir = tmp / ("shard" + std::to_string(i));
    opt.shard = {i, 3};
    const SweepReport r = runSweep(plan, fakeTrial, opt);
    sum += r.ran;
    shard_dirs.push_back(opt.out_dir);
  }
  EXPECT_EQ(sum, plan.grid.size());
  const std::string merged = tmp / "merged";
  const MergeReport m = mergeSweeps(merged, shard_dirs);
  EXPECT_EQ(m.copied, static_cast<int>(plan.grid.size()));
  EXPECT_TRUE(m.missing.empty());
  // Same file system: every file is a hard link to its shard's, nothing copied.
  EXPECT_EQ(m.files_linked, 2 * static_cast<int>(plan.grid.size()));  // trial.json, trajectory.csv
  EXPECT_EQ(m.files_copied, 0);
  EXPECT_TRUE(fs::equivalent(trialDir(merged, plan.grid[0]) + "/trial.json",
                             trialDir(shard_dirs[0], plan.grid[0]) + "/trial.json"));
  for (const auto& t : plan.grid) {
    const std::string a = trialDir(tmp / "all", t), b = trialDir(merged, t);
    EXPECT_EQ(comparableTrialJson(readJson(a + "/trial.json")),
              comparableTrialJson(readJson(b + "/trial.json")));
    EXPECT_EQ(readAll(a + "/trajectory.csv"), readAll(b + "/trajectory.csv"));
  }
  const Json ma = readJson(tmp / "all/manifest.json"), mm = readJson(merged + "/manifest.json");
  EXPECT_EQ(ma["grid"], mm["grid"]);
  EXPECT_EQ(ma["trials"], mm["trials"]);
  EXPECT_EQ(ma["scenarios"], mm["scenarios"]);
  EXPECT_EQ(mm["merged_from"].size(), 3u);

  // Merging the same shards again keeps one copy of each; a differing duplicate is refused.
  EXPECT_EQ(mergeSweeps(merged, shard_dirs).identical_duplicates,
            static_cast<int>(plan.grid.size()));
  const std::string victim = trialDir(shard_dirs[0], plan.grid[0]) + "/trial.json";
  Json j = readJson(victim);
  j["value"] = 42.0;
  writeJsonAtomic(victim, j);
  EXPECT_THROW(mergeSweeps(merged, shard_dirs), InputError);
  // Folders of another sweep are refused.
  opt.out_dir = tmp / "other";
  opt.shard = {};
  runSweep(makePlan({"ours"}, 2), fakeTrial, opt);
  EXPECT_THROW(mergeSweeps(tmp / "merged2", {shard_dirs[1], tmp / "other"}), InputError);
}

}  // namespace
}  // namespace ooe::runner
