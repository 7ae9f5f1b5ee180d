// The `tamp` command line: one subcommand per job. CLI11 lives only in this file (it costs
// ~10 s of compile time per translation unit); each subcommand's work is a function in its own
// file taking a plain options struct. Exit codes: exit_codes.h.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <exception>
#include <iostream>
#include <limits>

#include "error_line.h"
#include "exit_codes.h"
#include "graph_commands.h"
#include "option_values.h"
#include "output_file.h"
#include "plan_command.h"
#include "render_command.h"
#include "run_commands.h"
#include "tamp/common/data_dir.h"
#include "tamp/domains/run_record.h"
#include "tamp/domains/world_kind.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/search/search_factory.h"

namespace {

using namespace tamp::apps;

// The checks of every numeric option (option_values.h): the text is checked before CLI11
// converts it, so what CLI11 converts is in range and exact.
CLI::Validator integerIn(std::uint64_t min, std::uint64_t max) {
  return CLI::Validator(
      [=](std::string& text) {
        std::string error;
        parseInteger(text, min, max, error);
        return error;
      },
      std::to_string(min) + ".." + std::to_string(max));
}

CLI::Validator realIn(double min, double max) {
  return CLI::Validator(
      [=](std::string& text) {
        std::string error;
        parseReal(text, min, max, error);
        return error;
      },
      formatNumber(min) + ".." + formatNumber(max));
}

CLI::Validator memorySize() {
  return CLI::Validator(
      [](std::string& text) {
        std::string error;
        parseMemorySize(text, error);
        return error;
      },
      "SIZE");
}

// CLI11 says "A subcommand is required" for `tamp nosuch` (the word is taken for a missing
// subcommand): name the word and the commands instead. Returns the message, empty when every
// leading word is a subcommand.
std::string unknownSubcommand(const CLI::App& app, int argc, char** argv) {
  const CLI::App* current = &app;
  for (int i = 1; i < argc && !current->get_subcommands({}).empty(); ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') break;
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : current->get_subcommands({}))
      if (sub->get_name() == word) next = sub;
    if (next == nullptr) {
      std::string names;
      const auto subs = current->get_subcommands({});
      for (std::size_t k = 0; k < subs.size(); ++k)
        names += (k == 0 ? "" : k + 1 == subs.size() ? " or " : ", ") + subs[k]->get_name();
      const std::string parent = current == &app ? "tamp" : "tamp " + current->get_name();
      return parent + ": unknown command '" + word + "': expected " + names + " (" + parent +
             " --help)";
    }
    current = next;
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tamp: TMP-IDAN vs a grounded PDDL A* baseline on one geometric backend"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("tamp " TAMP_VERSION " (commit ") +
                                        tamp::domains::codeVersion() + ")");
  // One line per command-line error, long values cut (error_line.h).
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return cutLongTokens(std::string("tamp: ") + e.what() + " (tamp --help)") + "\n";
  });
  constexpr std::uint64_t kMaxU64 = std::numeric_limits<std::uint64_t>::max();
  constexpr double kMaxSeconds = 1e7;  // 116 days: a time limit above this is a typo
  int exit_code = kExitOk;

  // The world kind is parsed here, once; CLI11 stores an enum through its integer value.
  const CLI::Validator world_kind(
      [](std::string& text) -> std::string {
        const auto world = tamp::domains::parseWorldKind(text);
        if (!world) return text + ": expected symbolic or geometric";
        text = std::to_string(static_cast<int>(*world));
        return {};
      },
      "symbolic|geometric");

  // --- subcommands are registered below, one block each ---

  // AND/OR graph network (idan): demo, graph check, graph dot.
  DemoOptions demo{tamp::common::domainsDir() + "/clutter/clutter.graph.yaml",
                   "results/clutter_network.dot"};
  CLI::App* demo_cmd = app.add_subcommand(
      "demo",
      "Grow a clutter AND/OR graph network through a scripted sequence of re-arrangements and "
      "one failed execution (Workflow 1 with a stand-in motion level); print it and write DOT "
      "(and SVG when Graphviz is installed)");
  demo_cmd->add_option("--spec", demo.spec, "Graph spec (YAML or legacy text)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  demo_cmd->add_option("--out", demo.out_dot, "DOT file to write; the SVG goes beside it")
      ->capture_default_str();
  demo_cmd->add_flag("!--no-svg", demo.svg, "Do not render the SVG");
  demo_cmd->callback([&] { exit_code = runDemo(demo); });

  CLI::App* graph_cmd = app.add_subcommand("graph", "Validate or draw AND/OR graph specs");
  graph_cmd->require_subcommand(1);
  GraphCheckOptions check;
  CLI::App* check_cmd = graph_cmd->add_subcommand(
      "check", "Load and validate a spec (YAML, or the legacy text format) and summarise it");
  check_cmd->add_option("SPEC", check.spec, "Graph spec file")->required();
  check_cmd->callback([&] { exit_code = runGraphCheck(check); });
  GraphDotOptions dot{"", "-"};
  CLI::App* dot_cmd = graph_cmd->add_subcommand("dot", "Write the Graphviz DOT of a graph spec");
  dot_cmd->add_option("SPEC", dot.spec, "Graph spec file")->required();
  dot_cmd->add_option("-o,--out", dot.out, "Output file ('-' for stdout)")->capture_default_str();
  dot_cmd->callback([&] { exit_code = runGraphDot(dot); });

  // PDDL baseline (baseline_pddl): plan, pddl-write.
  PlanOptions plan;
  CLI::App* plan_cmd = app.add_subcommand(
      "plan",
      "Solve a PDDL problem with the grounded baseline planner; print the validated plan "
      "(IPC form, `; cost = N`) and statistics. Exit 3 bad input, 4 unsolvable, 5 limit");
  plan_cmd->add_option("DOMAIN", plan.domain_file, "PDDL domain file")
      ->required()
      ->check(CLI::ExistingFile);
  plan_cmd->add_option("PROBLEM", plan.problem_file, "PDDL problem file")
      ->required()
      ->check(CLI::ExistingFile);
  plan_cmd
      ->add_option("--search", plan.search,
                   "astar (eager, reopening), gbfs, ucs, wastar (eager weighted A*), lazy-gbfs, "
                   "lazy-wastar, or lama (Fast Downward's lama-first: lazy greedy, h_FF and "
                   "landmark count at unit cost, preferred operators; ignores --heuristic)")
      ->capture_default_str()
      ->check(CLI::IsMember(tamp::pddl::searchNames()));
  plan_cmd
      ->add_option("--heuristic", plan.heuristic,
                   "blind, goalcount, hmax, hadd, ff, lmcut or lmcount (landmark count)")
      ->capture_default_str()
      ->check(CLI::IsMember(tamp::pddl::heuristicNames()));
  plan_cmd->add_option("--weight", plan.weight, "Weight W of wastar / lazy-wastar (g + W h)")
      ->capture_default_str()
      ->check(integerIn(1, 1'000'000));
  plan_cmd->add_flag("--preferred", plan.preferred,
                     "Use the heuristic's preferred operators (h_FF, lmcount): preferred-only "
                     "open lists alternated with the others, boosted by 1000 after progress");
  plan_cmd
      ->add_option("--time-limit", plan.time_limit_s,
                   "Seconds for parse + grounding + search (0: none)")
      ->capture_default_str()
      ->check(realIn(0, kMaxSeconds));
  plan_cmd
      ->add_option("--memory-limit", plan.memory_limit,
                   "Resident memory limit, e.g. 4G or 512M (at most 1T)")
      ->check(memorySize());
  plan_cmd->add_flag("--json", plan.json, "Print one JSON object instead of the plan text");
  plan_cmd->add_flag("--strict", plan.strict,
                     "Reject a negative condition in a domain that does not declare "
                     ":negative-preconditions (accepted with a warning otherwise)");
  plan_cmd->callback([&] { exit_code = runPlan(plan); });

  PddlWriteOptions write;
  CLI::App* write_cmd = app.add_subcommand(
      "pddl-write", "Write a PDDL encoding (domain + generated problem) of a testbed domain");
  write_cmd->add_option("DOMAIN", write.domain, "clutter, hanoi, kitchen or multi_clutter")
      ->required()
      ->check(CLI::IsMember({"clutter", "hanoi", "kitchen", "multi_clutter"}));
  write_cmd->add_option("--radishes", write.radishes, "kitchen: radishes (default: one per diner)")
      ->check(integerIn(0, kMaxSymbolicObjects));
  write_cmd->add_option("--encoding", write.encoding, "Encoding variant (see domains/README.md)");
  write_cmd->add_option("--size", write.size, "Objects / discs / items")
      ->capture_default_str()
      ->check(integerIn(1, kMaxSymbolicObjects));
  write_cmd
      ->add_option("--seed", write.seed,
                   "Seed of the generated problem (clutter: the instance `tamp run --seed` "
                   "solves; the file is the first problem its PDDL loop writes)")
      ->capture_default_str()
      ->check(integerIn(0, kMaxU64));
  write_cmd
      ->add_option("--world", write.world,
                   "clutter: the world whose instance to write, symbolic or geometric (the "
                   "geometric scene's instance differs for the same seed)")
      ->transform(world_kind)
      ->default_str(std::string(tamp::domains::toString(write.world)));
  write_cmd->add_flag("--relevant-only", write.relevant_only,
                      "clutter: only the target, its blocking set and held objects (the problem "
                      "of the `+rel` planners)");
  write_cmd->add_option("-o,--out-dir", write.out_dir, "Directory to write into")
      ->capture_default_str();
  write_cmd->callback([&] { exit_code = runPddlWrite(write); });

  // Runs and comparisons of both planners on domain problems (run records, docs/run_records.md).
  RunOptions run;
  auto addRunOptions = [&](CLI::App* cmd, RunOptions& o, bool single) {
    cmd->add_option("--domain", o.domain, "Domain (clutter, hanoi, kitchen or multi_clutter)")
        ->capture_default_str();
    cmd->add_option("--policy", o.policy,
                    "hanoi: TMP-IDAN's move policy, schedule, oracle, uniform or lookahead "
                    "(default lookahead; docs/hanoi.md)");
    cmd->add_option("--network-reset", o.network_reset,
                    "hanoi TMP-IDAN: in-place (default: the next graph re-binds the live one, "
                    "work independent of the depth) or replay-all (also the earlier software's "
                    "reset: scan every graph so far, replay the last into a kept copy; same "
                    "choices, more work; docs/hanoi.md)");
    cmd->add_option("--world", o.world,
                    "geometric (Baxter, OMPL, Bullet) or symbolic (the blocking structure only, "
                    "for sizes motion planning cannot reach); hanoi: the PR2, symbolic by default")
        ->transform(world_kind)
        ->default_str(std::string(tamp::domains::toString(o.world)));
    if (single) {
      cmd->add_option("--planner", o.planner,
                      "idan, or the PDDL baseline: astar-<h>, gbfs-<h>, ucs with h in blind, "
                      "goalcount, hmax, hadd, ff, lmcut, lmcount, or lama (lazy greedy, h_FF + "
                      "landmarks, preferred operators); append @conditional|@counts|@chain for "
                      "another encoding")
          ->capture_default_str();
      cmd->add_option("--objects,--disks,--diners", o.objects,
                      "Objects on the table (geometric world: at most " +
                          std::to_string(kMaxGeometricObjects) + "); hanoi: disks; kitchen: diners")
          ->capture_default_str()
          ->check(integerIn(1, kMaxSymbolicObjects));
      cmd->add_option("--seed", o.seed, "Seed of the instance and of the failure model")
          ->capture_default_str()
          ->check(integerIn(0, kMaxU64));
      cmd->add_option("--trace", o.trace,
                      "Also write the run's trace (scene, executions, planner events; "
                      "docs/run_traces.md) to this JSON file, for `tamp render`");
      cmd->add_option("--scene", o.scene,
                      "Geometric clutter: a hand-built scene file (JSON: robot, table, objects, "
                      "target, storage and hand-over regions; domains/clutter/scenes/) instead of "
                      "the seeded generator; --objects is then the file's. Hanoi: a scene name "
                      "(standard, tight, blocking; docs/hanoi.md)");
    }
    cmd->add_option("--graph", o.graph,
                    single ? "Kitchen TMP-IDAN: the AND/OR graph spec file to run "
                             "(docs/graph_spec.md) instead of domains/kitchen/kitchen.graph.yaml"
                           : "Kitchen: the AND/OR graph spec file the idan runs run "
                             "(docs/graph_spec.md) instead of domains/kitchen/kitchen.graph.yaml; "
                             "the PDDL planners' runs do not read it");
    cmd->add_option("--targets", o.targets,
                    "multi_clutter: target objects, one task each, allotted to the robots")
        ->capture_default_str()
        ->check(integerIn(1, kMaxSymbolicObjects));
    cmd->add_option("--radishes", o.radishes,
                    "kitchen: radishes on the working table (default: one per diner)")
        ->check(integerIn(0, kMaxSymbolicObjects));
    cmd->add_flag("--failures", o.failures,
                  "Turn on the seeded execution-failure model (grasp/push 0.3, place/hand-over 0.1 "
                  "per execution)");
    cmd->add_option("--candidates", o.candidates,
                    "Candidate motions per transition before it counts as failed (Workflow 1's P)")
        ->capture_default_str()
        ->check(integerIn(1, 1000));
    cmd->add_option("--motion-planner", o.motion_planner,
                    "Geometric clutter's OMPL planner, 1 s per attempt: rrt (the paper's) or "
                    "rrtconnect (kitchen, multi_clutter and hanoi plan with RRTConnect, not read)")
        ->capture_default_str()
        ->check(CLI::IsMember({"rrt", "rrtconnect"}));
    cmd->add_option("--hand-over", o.hand_over,
                    "Geometric clutter's hand-over: in_air (the paper's dual-arm exchange; "
                    "through the table spot when it has no motion) or spot (the giver puts the "
                    "object on a table spot, the taker picks it up)")
        ->capture_default_str()
        ->check(CLI::IsMember({"in_air", "spot"}));
    cmd->add_option("--contacts", o.contacts,
                    "Geometric clutter and multi_clutter's simulated contacts: bullet (Bullet's "
                    "defaults: objects nothing touches creep about 1 mm per execution) or steady "
                    "(friction in the whole contact plane: they stay put; "
                    "docs/geometric_world.md). Default: bullet for clutter, steady for "
                    "multi_clutter")
        ->check(CLI::IsMember({"bullet", "steady"}));
    cmd->add_option("--grasp-angles", o.grasp_angles,
                    "Geometric multi_clutter: the targets' grasp angles of obstacle "
                    "identification (paper 5.2.1) from the Pandas' obstacle-free motion plans "
                    "(planned, the paper's) or the plane's 60-degree model (plane, as the "
                    "symbolic world); docs/multi_clutter.md")
        ->capture_default_str()
        ->check(CLI::IsMember({"planned", "plane"}));
    cmd->add_option("--target-grasp", o.target_grasp,
                    "Geometric clutter: whether the target has a grasp is asked of the motion "
                    "planner once per configuration by both planners (motion, paper 5.1.2) or "
                    "read from the blocking relation (relation)")
        ->capture_default_str()
        ->check(CLI::IsMember({"motion", "relation"}));
    cmd->add_option("--clutter-area", o.clutter_area,
                    "Geometric clutter generator: table area per object (m^2) of the clutter "
                    "area, which grows with --objects so that every size is as dense (about the "
                    "paper's); 0: a fixed 0.36 x 0.9 m area however few the objects")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--depth-limit", o.depth_limit,
                    "TMP-IDAN network depth limit; PDDL replan limit")
        ->capture_default_str()
        ->check(integerIn(1, 1'000'000'000));
    cmd->add_option(
           "--time-limit", o.time_limit_s,
           "Task-planning seconds per run, both planners (tp_time_s: TMP-IDAN's graph + "
           "search + knowledge base; the PDDL loop's writing, grounding, search and binding); "
           "past it the run ends with status time_limit")
        ->capture_default_str()
        ->check(realIn(0.001, kMaxSeconds));
    cmd->add_option("--wall-time-limit", o.wall_time_limit_s,
                    "Seconds for everything one run does (problem generation, task planning, "
                    "motion planning, execution); past it the run ends with status time_limit "
                    "(default: none; --time-limit still bounds task planning)")
        ->check(realIn(0.001, kMaxSeconds));
    cmd->add_option("--memory-limit", o.memory_limit,
                    "Resident memory of a run, e.g. 4G or 512M (at most 1T): the PDDL loop's "
                    "grounding and search and TMP-IDAN's loop stop past it, with status "
                    "memory_limit (default: none)")
        ->check(memorySize());
    cmd->add_flag("--count-states", o.count_states,
                  "PDDL runs: record in reachable_states the number of reachable states of the "
                  "first problem's ground task (exhaustive blind enumeration after the run, in no "
                  "timing field; -1 above --count-states-limit). For small instances");
    cmd->add_option("--count-states-limit", o.count_states_limit,
                    "Most states --count-states enumerates before it gives up (records -1)")
        ->capture_default_str()
        ->check(integerIn(1, 1'000'000'000'000));
    cmd->add_option("--out", o.out, "JSON Lines file to append to ('-': stdout)")
        ->capture_default_str();
  };
  CLI::App* run_cmd = app.add_subcommand(
      "run", "One planner on one problem: one run record (JSON line). Exit 4 unsolved, 5 limit");
  addRunOptions(run_cmd, run, true);
  // The symbolic world is the default of hanoi (fast, its facts derived from the geometric
  // scene) and kitchen (its geometric world is the paper's problem only).
  auto symbolicHanoiByDefault = [](CLI::App* cmd, RunOptions& o) {
    if ((o.domain == "hanoi" || o.domain == "kitchen") && cmd->get_option("--world")->count() == 0)
      o.world = tamp::domains::WorldKind::kSymbolic;
  };
  run_cmd->callback([&] {
    symbolicHanoiByDefault(run_cmd, run);
    exit_code = runRun(run);
  });

  CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare",
      "Several planners on the same instances (sizes x seeds), one run record each; progress on "
      "stderr. Tables and plots: analysis/tamp_report.py");
  addRunOptions(compare_cmd, compare.base, false);
  compare_cmd->add_option("--objects,--disks,--diners", compare.objects, "Sizes, e.g. 4,8,16,32,64")
      ->delimiter(',')
      ->capture_default_str()
      ->check(integerIn(1, kMaxSymbolicObjects));
  compare_cmd->add_option("--seeds", compare.seeds, "Seeds 1..N per size")
      ->capture_default_str()
      ->check(integerIn(1, 1'000'000));
  compare_cmd
      ->add_option("--planners", compare.planners, "Planners, e.g. idan,astar-ff,astar-blind")
      ->delimiter(',')
      ->capture_default_str();
  compare_cmd
      ->add_option("--shard", compare.shard,
                   "k/n: run only every n-th run starting at the k-th (job arrays); shards "
                   "merge by concatenation")
      ->capture_default_str();
  compare_cmd->add_flag("--isolate", compare.isolate,
                        "Run each run in a child process: a crash is recorded internal_error, a "
                        "run past --isolate-timeout is killed and recorded time_limit, and the "
                        "sweep goes on");
  compare_cmd
      ->add_option("--isolate-timeout", compare.isolate_timeout_s,
                   "Seconds after which an isolated run is killed (default: 10 x --time-limit "
                   "+ 60)")
      ->check(realIn(0.1, kMaxSeconds));
  compare_cmd->add_flag("--resume", compare.resume,
                        "Skip the runs already recorded in --out (same domain, planner, world, "
                        "objects, seed, failures)");
  compare_cmd->callback([&] {
    symbolicHanoiByDefault(compare_cmd, compare.base);
    exit_code = runCompare(compare);
  });

  RenderOptions render;
  CLI::App* render_cmd = app.add_subcommand(
      "render",
      "Pictures (top-down SVG + PNG: start, end with re-arranged paths, network) and a 3-D replay "
      "page of a run trace (`tamp run --trace`), or the picture of a scene file");
  render_cmd->add_option("TRACE", render.trace, "Run trace (docs/run_traces.md)");
  render_cmd->add_option("--scene", render.scene, "Draw this scene file alone (no trace)");
  render_cmd->add_option("--out", render.out_dir, "Folder for the SVG and PNG pictures");
  render_cmd->add_option("--html", render.html, "Replay page to write (static, no server)");
  render_cmd->add_option("--robots-dir", render.robots_dir, "URDF models (default: the project's)");
  render_cmd->callback([&] { exit_code = runRender(render); });

  if (const std::string unknown = unknownSubcommand(app, argc, argv); !unknown.empty()) {
    printError(unknown);
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
    // What the command wrote to stdout must have arrived (a full disk, a closed pipe).
    flushStdout();
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  } catch (const OutputError& e) {
    printError(std::string("tamp: error: ") + e.what());
    return exit_code == kExitOk ? kExitBadInput : exit_code;
  } catch (const std::exception& e) {
    printError(std::string("tamp: internal error: ") + e.what());
    return kExitInternalError;
  }
  return exit_code;
}
