#include "graph_commands.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <utility>

#include "error_line.h"
#include "exit_codes.h"
#include "output_file.h"
#include "tamp/common/process.h"
#include "tamp/idan/dot_export.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/task_planner.h"
#include "tamp/idan/tmp_idan_loop.h"

namespace tamp::apps {
namespace {

using namespace tamp::idan;

// What the stand-in motion level answers for a hyper-arc in a given graph of the demo.
enum class MotionOutcome { kExecuted, kNoMotion, kAllExecutionsFail };

// The demo's script: graph index and arc name -> outcome; anything unlisted executes.
const std::map<std::pair<std::size_t, std::string>, MotionOutcome>& demoScript() {
  static const std::map<std::pair<std::size_t, std::string>, MotionOutcome> script = {
      {{0, "grasp_target"}, MotionOutcome::kNoMotion},            // a blocker occludes it
      {{0, "push_largest_object"}, MotionOutcome::kNoMotion},     // blocker small: grasp it
      {{0, "store_from_right_arm_a"}, MotionOutcome::kNoMotion},  // held by the left arm
      {{1, "grasp_target"}, MotionOutcome::kNoMotion},            // a large box occludes it
      {{2, "grasp_target"}, MotionOutcome::kAllExecutionsFail},   // every grasp slips
  };
  return script;
}

MotionOutcome scriptedOutcome(std::size_t graph, const std::string& arc) {
  auto it = demoScript().find({graph, arc});
  return it == demoScript().end() ? MotionOutcome::kExecuted : it->second;
}

std::string actionsText(const HyperArc& arc) {
  std::string text;
  for (const Action& a : arc.actions)
    text += (text.empty() ? "" : ", ") + a.name + "[" + a.role + "]";
  return text.empty() ? "(symbolic)" : text;
}

int reportError(const std::exception& e) {
  printError(std::string("tamp: error: ") + e.what());
  return kExitBadInput;
}

// A network that is not solved: 5 when the depth limit ended it, else 4 (exit_codes.h).
int exitCodeOf(NetworkStatus status) {
  switch (status) {
    case NetworkStatus::kSolved:
      return kExitOk;
    case NetworkStatus::kDepthLimit:
      return kExitLimit;
    default:
      return kExitUnsolved;
  }
}

}  // namespace

SvgResult renderSvg(const std::string& dot_path, const std::string& svg_path) {
  // An argument vector, no shell: any character in a path stays part of that path. A leading
  // '-' would read as an option of dot, so such a relative path is spelled "./-...".
  const auto arg = [](const std::string& p) { return p.rfind('-', 0) == 0 ? "./" + p : p; };
  const common::ProcessResult r =
      common::runProcess({"dot", "-Tsvg", arg(dot_path), "-o" + arg(svg_path)});
  if (!r.started) return SvgResult::kNoGraphviz;
  return r.exit_code == 0 ? SvgResult::kWritten : SvgResult::kFailed;
}

int runDemo(const DemoOptions& options) {
  std::shared_ptr<const AndOrGraph> graph;
  try {
    graph = loadGraphSpec(options.spec);
  } catch (const GraphError& e) {
    return reportError(e);
  }
  std::cout << "AND/OR graph network demo: graph '" << graph->name() << "' (" << graph->numNodes()
            << " nodes, " << graph->numArcs() << " hyper-arcs) from " << options.spec << "\n"
            << "Scripted motion level: no motion for the target twice, a push, a handover, then\n"
            << "every grasp of the target fails in execution (retry graph), then it succeeds.\n\n";

  // The stand-in TMP interface answers from the script and prints each Workflow 1 request.
  class ScriptedTmp final : public TmpInterface {
   public:
    explicit ScriptedTmp(const AndOrGraph& graph) : graph_(graph) {}
    ConfigurationId currentConfiguration() override { return configuration_; }
    TransitionResult execute(const AugmentedGraph& g, ArcId arc) override {
      if (g.index() != last_graph_) {
        last_graph_ = g.index();
        std::cout << "NAG  " << g.rootLabel() << " bound to configuration " << g.configuration()
                  << "\n";
      }
      const HyperArc& h = graph_.arc(arc);
      std::cout << "G" << g.index() << "   FNOTS -> " << std::left << std::setw(32) << h.name
                << std::setw(60) << actionsText(h);
      switch (scriptedOutcome(g.index(), h.name)) {
        case MotionOutcome::kNoMotion:
          std::cout << "no motion: marked infeasible\n";
          return TransitionResult::noMotion();
        case MotionOutcome::kAllExecutionsFail:
          std::cout << "every candidate failed in execution: NULL (retry graph)\n";
          return TransitionResult::allFailed();
        case MotionOutcome::kExecuted:
          break;
      }
      std::cout << "executed, nc = " << ++configuration_ << "\n";
      return TransitionResult::executed(configuration_);
    }

   private:
    const AndOrGraph& graph_;
    ConfigurationId configuration_ = 0;
    std::size_t last_graph_ = static_cast<std::size_t>(-1);
  } tmp(*graph);

  // Workflow 1 itself is the library's loop; the demo only supplies the motion level.
  TaskPlanner planner(graph);
  const TmpIdanResult run = runTmpIdan(planner, tmp);
  std::cout << "\nWorkflow 1 ended: " << toString(run.status) << ", " << run.no_motion
            << " transitions without motion, " << run.null_results << " NULL, " << run.executed
            << " executed\n";

  const GraphNetwork& network = planner.network();
  std::cout << "\nNetwork: " << toString(network.status()) << " at depth d = " << network.depth()
            << "\n\n  graph  configuration  outcome                 executed hyper-arcs\n";
  for (std::size_t i = 0; i < network.finishedGraphs().size(); ++i) {
    const GraphSummary& s = network.finishedGraphs()[i];
    std::cout << "  G" << std::left << std::setw(5) << i << " " << std::setw(14) << s.configuration
              << " " << std::setw(23) << toString(s.outcome) << " ";
    for (ArcId a : network.executedArcs(s)) std::cout << graph->arc(a).name << " ";
    std::cout << "\n";
  }

  try {
    // The default output folder (results/) is made when missing, as a sweep's would be.
    const std::filesystem::path parent = std::filesystem::path(options.out_dot).parent_path();
    std::error_code ignored;
    if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
    OutputFile dot(options.out_dot, OutputFile::Mode::kTruncate);
    writeNetworkDot(dot.stream(), network);
    dot.close();
  } catch (const OutputError& e) {
    return reportError(e);
  }
  std::cout << "\nDOT written to " << options.out_dot << "\n";
  if (options.svg) {
    std::string svg = options.out_dot;
    if (svg.size() > 4 && svg.substr(svg.size() - 4) == ".dot") svg.resize(svg.size() - 4);
    svg += ".svg";
    switch (renderSvg(options.out_dot, svg)) {
      case SvgResult::kWritten:
        std::cout << "SVG written to " << svg << "\n";
        break;
      case SvgResult::kNoGraphviz:
        std::cout << "SVG not written: Graphviz' dot is not installed\n";
        break;
      case SvgResult::kFailed:
        printError("tamp: error: " + svg + ": Graphviz' dot could not write the SVG");
        return kExitBadInput;
    }
  }
  return exitCodeOf(network.status());
}

int runGraphCheck(const GraphCheckOptions& options) {
  try {
    const auto graph = loadGraphSpec(options.spec);
    std::size_t and_arcs = 0, augmented = 0, success = 0, failure = 0;
    for (ArcId a = 0; a < graph->numArcs(); ++a) {
      and_arcs += graph->arc(a).children.size() > 1;
      augmented += graph->arc(a).augmented;
    }
    for (NodeId t : graph->terminals())
      (graph->node(t).terminal == Terminal::kSuccess ? success : failure)++;
    std::cout << options.spec << ": graph '" << graph->name() << "' is valid\n"
              << "  nodes " << graph->numNodes() << " (success " << success << ", failure "
              << failure << ", root " << (graph->root() ? graph->node(*graph->root()).name : "-")
              << ")\n  hyper-arcs " << graph->numArcs() << " (AND " << and_arcs << ", augmented "
              << augmented << ")\n  cheapest solution cost " << cheapestSolutionCost(*graph)
              << "\n";
    return kExitOk;
  } catch (const GraphError& e) {
    return reportError(e);
  }
}

int runGraphDot(const GraphDotOptions& options) {
  try {
    const auto graph = loadGraphSpec(options.spec);
    OutputFile out(options.out, OutputFile::Mode::kTruncate);
    writeDot(out.stream(), *graph);
    out.close();
    return kExitOk;
  } catch (const GraphError& e) {
    return reportError(e);
  } catch (const OutputError& e) {
    return reportError(e);
  }
}

}  // namespace tamp::apps
