// Ordinary bad input through the `tamp` binary: exit 2 (command line) or 3 (input file) with
// one line on stderr that says what was expected; exit 1 is left to bugs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_runner.h"

namespace {

using tamp::test::runTamp;

std::size_t lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// Exit `code`, one stderr line holding `expected`.
void expectRefused(const std::string& args, int code, const std::string& expected) {
  const auto r = runTamp(args);
  EXPECT_EQ(r.exit_code, code) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(lines(r.err), 1u) << args << "\n" << r.err;
}

TEST(CliBadInput, NumbersAreNeverWrappedAndTheRangeIsStated) {
  const std::string run = "run --world symbolic --planner idan ";
  expectRefused(run + "--objects 4294967297", 2,
                "--objects: '4294967297': expected an integer from 1 to 1000000");
  expectRefused(run + "--objects 2147483648", 2, "expected an integer from 1 to 1000000");
  expectRefused(run + "--objects -4", 2, "'-4': expected an integer from 1 to 1000000");
  expectRefused(run + "--seed -1", 2,
                "--seed: '-1': expected an integer from 0 to 18446744073709551615");
  expectRefused(run + "--seed 18446744073709551616", 2, "from 0 to 18446744073709551615");
  expectRefused(run + "--time-limit nan", 2,
                "--time-limit: 'nan': expected a number from 0.001 to 1e+07");
  expectRefused(run + "--candidates 1.5", 2, "expected an integer from 1 to 1000");
  expectRefused("compare --world symbolic --objects 4,0 --seeds 1 --planners idan", 2,
                "'0': expected an integer from 1 to 1000000");
  for (const char* shard : {"1/-2", "1/2x", "1/2/3", "3/2"})
    expectRefused(std::string("compare --world symbolic --objects 4 --seeds 1 --planners idan "
                              "--shard ") +
                      shard,
                  2, std::string("--shard '") + shard + "': expected k/n with 1 <= k <= n");
  const std::string hanoi = TAMP_DOMAINS_DIR "/hanoi/pddl/hanoi-classic.pddl";
  expectRefused("plan " + hanoi + " " + hanoi + " --memory-limit 1e30G", 2,
                "'1e30G': expected a size such as 4G, 512M or 64K, from 1 byte to 1T");
  expectRefused("pddl-write hanoi --size 0", 2, "expected an integer from 1 to");
  // Sizes whose problem would pass the 64 MiB input cap are refused before any is generated
  // (a 20,000-object multi_clutter problem took minutes and 10 GB to write 2.8 GB).
  expectRefused("pddl-write multi_clutter --size 2001", 2,
                "multi_clutter problems are written for at most 2000");
  expectRefused("pddl-write hanoi --size 1000000", 2, "hanoi problems are written for at most");
  expectRefused("pddl-write clutter --size 20001", 2, "clutter problems are written for at most");
  // The largest seed is a seed, not an error.
  const auto max_seed = runTamp(run + "--objects 4 --seed 18446744073709551615");
  EXPECT_EQ(max_seed.exit_code, 0) << max_seed.err;
  EXPECT_NE(max_seed.out.find("\"seed\":18446744073709551615"), std::string::npos);
}

TEST(CliBadInput, TheGeometricWorldStatesItsMaximum) {
  expectRefused("run --objects 500", 2, "the geometric world takes at most 64 objects");
  expectRefused("compare --objects 4,65 --seeds 1 --planners idan", 2, "at most 64 objects");
}

TEST(CliBadInput, UnknownCommandsAndVersion) {
  expectRefused("nosuch", 2,
                "tamp: unknown command 'nosuch': expected demo, graph, plan, pddl-write, run, "
                "compare or render");
  expectRefused("graph nosuch", 2, "tamp graph: unknown command 'nosuch': expected check or dot");
  const auto version = runTamp("--version");
  EXPECT_EQ(version.exit_code, 0) << version.err;
  EXPECT_EQ(version.out.rfind("tamp 0.", 0), 0u) << version.out;
  EXPECT_NE(version.out.find("(commit "), std::string::npos) << version.out;
}

TEST(CliBadInput, AnOutputFolderThatIsMissingIsBadInput) {
  const std::string out = ::testing::TempDir() + "/no_such_folder/x.jsonl";
  expectRefused("run --world symbolic --objects 4 --out " + out, 3,
                out + ": cannot open for appending");
  expectRefused("compare --world symbolic --objects 4 --seeds 1 --planners idan --out " + out, 3,
                out + ": cannot open for appending");
}

TEST(CliBadInput, NamesThatAreNotUtf8StillGiveJson) {
  const std::string dir = ::testing::TempDir();
  const std::string domain = dir + "/latin1_domain.pddl", problem = dir + "/latin1_problem.pddl";
  std::ofstream(domain) << "(define (domain d) (:requirements :strips) (:predicates (p ?x) (q ?x))"
                           " (:action a :parameters (?x) :precondition (p ?x) :effect (q ?x)))";
  std::ofstream(problem) << "(define (problem q) (:domain d) (:objects ob\xff\xfe) (:init (p "
                            "ob\xff\xfe)) (:goal (q ob\xff\xfe)))";
  const auto r = runTamp("plan " + domain + " " + problem + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"status\":\"solved\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\xEF\xBF\xBD"), std::string::npos) << "U+FFFD for the bytes";
}

TEST(CliBadInput, AHugeTokenIsCutInTheMessage) {
  const std::string path = ::testing::TempDir() + "/huge_token.pddl";
  std::ofstream(path) << "(define (domain d) (:requirements :" << std::string(1'000'000, 'x')
                      << "))";
  const auto r = runTamp("plan " + path + " " + path);
  EXPECT_EQ(r.exit_code, 3) << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 1000u);
  EXPECT_NE(r.err.find(path + ":1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" characters)"), std::string::npos) << r.err;
  expectRefused("run --planner " + std::string(100'000, 'a'), 2,
                "aaa... (100000 characters): expected idan");
}

TEST(CliBadInput, EmptyFilesAndFoldersAreNamedForWhatTheyAre) {
  const std::string dir = ::testing::TempDir() + "/a_folder.graph.yaml";
  std::filesystem::create_directories(dir);
  expectRefused("graph check " + dir, 3, dir + ": is a directory, expected a regular file");
  const std::string empty = ::testing::TempDir() + "/empty.graph";
  std::ofstream{empty};
  expectRefused("graph check " + empty, 3, empty + ":1: the file is empty");
}

// The real-Baxter scene file with `edit` applied to its text (search -> replace), written to
// the test's folder; the path.
std::string editedScene(const std::string& name, const std::string& search,
                        const std::string& replace) {
  std::ifstream in(TAMP_DOMAINS_DIR "/clutter/scenes/real_baxter.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(search);
  EXPECT_NE(at, std::string::npos) << search;
  if (at != std::string::npos) text.replace(at, search.size(), replace);
  const std::string path = ::testing::TempDir() + "/" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

TEST(CliBadInput, SceneFilesNameTheFileAndTheField) {
  const std::string run = "run --planner idan --scene ";
  const std::string robot = editedScene("no_robot", "\"robot\"", "\"robots\"");
  expectRefused(run + robot, 3, robot + ": robot: missing");
  const std::string model = editedScene("pr2", "\"model\": \"baxter\"", "\"model\": \"pr2\"");
  expectRefused(run + model, 3, model + ": robot.model: expected baxter");
  const std::string no_target = editedScene("no_target", "\"target\": true", "\"target\": false");
  expectRefused(run + no_target, 3, no_target + ": movable: expected one object with");
  const std::string radius = editedScene("radius", "\"radius\": 0.016", "\"radius\": -1");
  expectRefused(run + radius, 3, radius + ": movable[0].shape.radius: expected a positive number");
  const std::string storage = editedScene("storage", "\"storage\"", "\"store\"");
  expectRefused(run + storage, 3, storage + ": regions: expected a region named \"storage\"");
  const std::string no_room =
      editedScene("no_room", "\"size\": [0.78, 0.4]", "\"size\": [0.05, 0.05]");
  expectRefused(run + no_room, 3, no_room + ": regions: the region \"storage\" has no slot");
  const std::string table = editedScene("table", "\"name\": \"table\"", "\"name\": \"desk\"");
  expectRefused(run + table, 3, table + ": fixed: expected a body named \"table\"");
  const std::string missing = ::testing::TempDir() + "/no_such_scene.json";
  expectRefused(run + missing, 3, missing);
  expectRefused("run --world symbolic --scene " + robot, 2, "a scene file is a geometric problem");
}

TEST(CliBadInput, DemoAsTheReadmeShowsIt) {
  // `tamp demo` writes results/clutter_network.dot: results/ is made when missing.
  const std::string dir = ::testing::TempDir() + "/demo_cwd";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const auto r = runTamp("demo --no-svg");
  std::filesystem::current_path(cwd);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/results/clutter_network.dot"));
}

}  // namespace
