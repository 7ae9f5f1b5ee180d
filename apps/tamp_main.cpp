// The `tamp` command line: one subcommand per job. CLI11 lives only in this file (it costs
// ~10 s of compile time per translation unit); each subcommand's work is a function in its own
// file taking a plain options struct. Exit codes: exit_codes.h.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "exit_codes.h"
#include "graph_commands.h"
#include "plan_command.h"

int main(int argc, char** argv) {
  using namespace tamp::apps;
  CLI::App app{"tamp: TMP-IDAN vs a grounded PDDL A* baseline on one geometric backend"};
  app.require_subcommand(1);
  int exit_code = kExitOk;

  // --- subcommands are registered below, one block each ---

  // AND/OR graph network (idan): demo, graph check, graph dot.
  DemoOptions demo{TAMP_DOMAINS_DIR "/clutter/clutter.graph.yaml", "results/clutter_network.dot"};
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
      "plan", "Solve a PDDL problem with the grounded baseline planner; print the validated plan "
              "(IPC form, `; cost = N`) and statistics. Exit 3 bad input, 4 unsolvable, 5 limit");
  plan_cmd->add_option("DOMAIN", plan.domain_file, "PDDL domain file")->required()->check(CLI::ExistingFile);
  plan_cmd->add_option("PROBLEM", plan.problem_file, "PDDL problem file")->required()->check(CLI::ExistingFile);
  plan_cmd->add_option("--search", plan.search, "astar (eager, reopening), gbfs or ucs")
      ->capture_default_str()
      ->check(CLI::IsMember({"astar", "gbfs", "ucs"}));
  plan_cmd->add_option("--heuristic", plan.heuristic, "blind, goalcount, hmax, hadd, ff or lmcut")
      ->capture_default_str()
      ->check(CLI::IsMember({"blind", "goalcount", "hmax", "hadd", "ff", "lmcut"}));
  plan_cmd->add_option("--time-limit", plan.time_limit_s, "Seconds for parse + grounding + search (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  plan_cmd->add_option("--memory-limit", plan.memory_limit, "Resident memory limit, e.g. 4G or 512M");
  plan_cmd->add_flag("--json", plan.json, "Print one JSON object instead of the plan text");
  plan_cmd->callback([&] { exit_code = runPlan(plan); });

  PddlWriteOptions write;
  CLI::App* write_cmd = app.add_subcommand(
      "pddl-write", "Write a PDDL encoding (domain + generated problem) of a testbed domain");
  write_cmd->add_option("DOMAIN", write.domain, "clutter, hanoi, kitchen or multi_clutter")
      ->required()
      ->check(CLI::IsMember({"clutter", "hanoi", "kitchen", "multi_clutter"}));
  write_cmd->add_option("--encoding", write.encoding, "Encoding variant (see domains/README.md)");
  write_cmd->add_option("--size", write.size, "Objects / discs / items")->capture_default_str()->check(CLI::PositiveNumber);
  write_cmd->add_option("--seed", write.seed, "Seed of the generated problem")->capture_default_str();
  write_cmd->add_option("-o,--out-dir", write.out_dir, "Directory to write into")->capture_default_str();
  write_cmd->callback([&] { exit_code = runPddlWrite(write); });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "tamp: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return exit_code;
}
