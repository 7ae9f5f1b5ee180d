// Sweeps survive: `compare --isolate` records a run that crashes or hangs and goes on;
// `compare --resume` runs only what the output file does not hold yet.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.h"
#include "json_lines.h"

extern char** environ;

namespace {

using tamp::test::runTamp;

std::vector<nlohmann::json> records(const std::string& text) {
  return tamp::test::parseJsonLines(text);
}

// Sets an environment variable for the scope (the child `tamp` processes inherit it).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { setenv(name, value, 1); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ~ScopedEnv() { unsetenv(name_); }

 private:
  const char* name_;
};

TEST(CliSweep, AnIsolatedRunThatCrashesIsRecordedAndTheSweepGoesOn) {
  const ScopedEnv abort_seed("TAMP_TEST_ABORT_SEED", "2");
  const auto r = runTamp(
      "compare --isolate --world symbolic --objects 4,8 --seeds 3 --planners idan,lama --out -");
  EXPECT_EQ(r.exit_code, 1) << "runs ended in an internal error: exit 1\n" << r.err;
  const auto all = records(r.out);
  ASSERT_EQ(all.size(), 12u) << r.out;
  for (const auto& rec : all) {
    if (rec["seed"] == 2) {
      EXPECT_EQ(rec["status"], "internal_error") << rec.dump();
      EXPECT_NE(rec["error"].get<std::string>().find("signal 6"), std::string::npos) << rec.dump();
    } else {
      EXPECT_EQ(rec["status"], "solved") << rec.dump();
    }
  }
  // The run on its own does crash (the injected fault is real, a signal, no exit code).
  const auto alone = runTamp("run --world symbolic --objects 4 --seed 2");
  EXPECT_EQ(alone.exit_code, -1);
  EXPECT_TRUE(alone.out.empty());
}

TEST(CliSweep, AnIsolatedRunThatHangsIsKilledAndRecordedAsTimeLimited) {
  // Blind A* at 64 objects searches for its whole minute; the sweep kills it after 1 s.
  const auto r = runTamp(
      "compare --isolate --isolate-timeout 1 --world symbolic --objects 4,64 --seeds 1 "
      "--planners astar-blind --time-limit 60 --out -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto all = records(r.out);
  ASSERT_EQ(all.size(), 2u) << r.out;
  EXPECT_EQ(all[0]["objects"], 4);
  EXPECT_EQ(all[0]["status"], "solved");
  EXPECT_EQ(all[1]["objects"], 64);
  EXPECT_EQ(all[1]["status"], "time_limit");
  EXPECT_NE(all[1]["error"].get<std::string>().find("killed after 1 s"), std::string::npos)
      << all[1].dump();
}

// What /proc/PID/stat says ("pid (name) state ppid ... utime ..."); nothing once it is gone.
struct ProcessStat {
  char state = 0;
  pid_t parent = 0;
  long user_ticks = 0;  ///< CPU time in user mode, in clock ticks
};

std::optional<ProcessStat> processStat(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return std::nullopt;
  std::istringstream rest(line.substr(line.rfind(')') + 1));
  ProcessStat s;
  rest >> s.state >> s.parent;
  std::string skipped;
  for (int field = 5; field < 14; ++field) rest >> skipped;
  rest >> s.user_ticks;
  return s;
}

std::optional<pid_t> childOf(pid_t parent) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto s = processStat(static_cast<pid_t>(std::stol(name)));
    if (s && s->parent == parent) return static_cast<pid_t>(std::stol(name));
  }
  return std::nullopt;
}

bool hasEnded(pid_t pid) {
  const auto s = processStat(pid);
  return !s || s->state == 'Z' || s->state == 'X';  // gone, or a zombie nobody reaped yet
}

// Polls `done` every 50 ms for at most `bound`: a liveness check, not a timing one.
template <class Done>
bool eventually(Done done, std::chrono::seconds bound) {
  const auto until = std::chrono::steady_clock::now() + bound;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

TEST(CliSweep, AnIsolatedRunEndsWithTheSweepThatStartedIt) {
  // Blind A* at 64 objects searches for its whole minute; the sweep is ended (SIGTERM, which a
  // batch system sends to the sweep alone) while its child runs.
  const std::string out = ::testing::TempDir() + "/sweep_ended.jsonl";
  std::vector<std::string> args{TAMP_BINARY,   "compare",      "--isolate", "--world", "symbolic",
                                "--objects",   "64",           "--seeds",   "1",       "--planners",
                                "astar-blind", "--time-limit", "60",        "--out",   out};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t sweep = 0;
  ASSERT_EQ(posix_spawn(&sweep, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  std::optional<pid_t> run;
  // Under way: the child has searched for 0.3 s of CPU time (so it is past its start-up).
  const bool started = eventually(
      [&] {
        run = childOf(sweep);
        const auto s = run ? processStat(*run) : std::nullopt;
        return s && s->user_ticks * 1000 >= 300 * sysconf(_SC_CLK_TCK);
      },
      std::chrono::seconds(60));
  kill(sweep, SIGTERM);
  int status = 0;
  waitpid(sweep, &status, 0);
  ASSERT_TRUE(started) << "the sweep started no isolated run";
  const bool ended = eventually([&] { return hasEnded(*run); }, std::chrono::seconds(30));
  if (!ended) kill(*run, SIGKILL);
  EXPECT_TRUE(ended) << "the isolated run " << *run << " outlived its sweep";
}

TEST(CliSweep, IsolatedRecordsEqualInProcessOnesApartFromTimings) {
  const std::string args =
      "compare --world symbolic --objects 8 --seeds 2 --planners idan,lama "
      "--failures --out -";
  const auto isolated = records(runTamp(args + " --isolate").out);
  const auto together = records(runTamp(args).out);
  ASSERT_EQ(isolated.size(), 4u);
  ASSERT_EQ(together.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    for (const char* field : {"planner", "seed", "status", "depth", "plans", "executions",
                              "execution_failures", "objects_rearranged", "states_expanded"})
      EXPECT_EQ(isolated[i][field], together[i][field]) << i << " " << field;
}

TEST(CliSweep, ResumeRunsOnlyWhatTheFileDoesNotHold) {
  const std::string out = ::testing::TempDir() + "/resume_sweep.jsonl";
  std::filesystem::remove(out);
  const std::string base =
      "compare --world symbolic --objects 4,8 --planners idan,lama --out " + out;
  ASSERT_EQ(runTamp(base + " --seeds 2").exit_code, 0);
  ASSERT_EQ(records(tamp::test::slurp(out)).size(), 8u);
  const auto resumed = runTamp(base + " --seeds 3 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("8 runs already in " + out + " skipped"), std::string::npos)
      << resumed.err;
  const auto all = records(tamp::test::slurp(out));
  ASSERT_EQ(all.size(), 12u);
  std::map<std::string, int> seen;  // every run once
  for (const auto& r : all)
    ++seen[r["planner"].get<std::string>() + "/" + r["objects"].dump() + "/" + r["seed"].dump()];
  EXPECT_EQ(seen.size(), 12u);
  // Nothing left to do: nothing appended.
  ASSERT_EQ(runTamp(base + " --seeds 3 --resume").exit_code, 0);
  EXPECT_EQ(records(tamp::test::slurp(out)).size(), 12u);
  // A different failure setting is a different run.
  ASSERT_EQ(runTamp(base + " --seeds 1 --failures --resume").exit_code, 0);
  EXPECT_EQ(records(tamp::test::slurp(out)).size(), 16u);
}

TEST(CliSweep, ResumeRefusesAFileThatIsNotRecords) {
  const std::string out = ::testing::TempDir() + "/resume_garbage.jsonl";
  std::ofstream(out) << "{\"domain\":\"clutter\"}\n";
  const auto r = runTamp(
      "compare --world symbolic --objects 4 --seeds 1 --planners idan --resume --out " + out);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(out + ":1: expected a run record"), std::string::npos) << r.err;
  EXPECT_EQ(runTamp("compare --world symbolic --resume --out -").exit_code, 2);
}

}  // namespace
