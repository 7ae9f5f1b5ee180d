#pragma once
// The kitchen domain's problem writer and action binding for the PDDL-TAMP loop
// (tamp/pddl/pddl_tamp_loop.h), on domains/kitchen/pddl/kitchen.pddl: the knowledge base's state
// (where every item is, what each arm holds, where the base stands, what is washed, cooking,
// cooked, which plates and cups are set) and the layout's facts (which arm reaches which place,
// which radish is in front of which cabbage), the table set and every radish at its initial pose
// as the goal; what the knowledge base learned of failed executions as `no-motion` / `no-route`
// facts, a lost item at no place. Every action of the encoding binds to one primitive of the
// world.
#include <map>
#include <string>
#include <vector>

#include "tamp/domains/kitchen/kitchen_knowledge_base.h"
#include "tamp/pddl/action_binding.h"
#include "tamp/pddl/tamp_problem_writer.h"

namespace tamp::domains::kitchen {

/// The PDDL names: items "cabbage1", "radish1", "glass1"; places "cabbage-home-1",
/// "radish-home-1", "aside-1", "staging", "microwave", "dishwasher-top-1", "glass-home-1",
/// "plate-1", "cup-1"; areas "start", "working-table", "meal-table", "dishwasher"; arms "left",
/// "right".
std::string pddlName(const Item& item);
std::string pddlName(const Place& place);
std::string pddlName(Area area);

/// The problem of `state` on `layout` (what KitchenProblemWriter writes from its KB), with what
/// is `learned` infeasible in it as `no-route`, `no-motion` (with the approach of its place as it
/// stands now: `approach`, `was-at`, `was-empty`) and `no-motion-anywhere` facts.
std::string writeKitchenProblem(const KitchenLayout& layout, const KitchenState& state,
                                const KitchenLearned& learned = {});
/// The domain file, domains/kitchen/pddl/kitchen.pddl.
std::string kitchenDomainFile();

class KitchenProblemWriter final : public pddl::TampProblemWriter {
 public:
  explicit KitchenProblemWriter(const KitchenKnowledgeBase& kb);
  const pddl::Domain& domain() const override { return domain_; }
  std::string writeProblem() override;
  bool goalReached() const override { return kb_.goalReached(); }
  double knowledgeBaseSeconds() const override { return kb_seconds_; }

 private:
  const KitchenKnowledgeBase& kb_;
  pddl::Domain domain_;
  double kb_seconds_ = 0.0;
};

class KitchenActionBinding final : public pddl::ActionBinding<Primitive> {
 public:
  /// Names of the instance of `state` (its item and place counts).
  explicit KitchenActionBinding(const KitchenState& state);
  /// Throws std::logic_error for an action schema kitchen.pddl does not have.
  void prepare(const pddl::GroundTask& task) override;
  std::optional<Primitive> bind(int schema, const std::vector<int>& args) const override;

 private:
  enum class Schema { kNavigate, kPick, kPlace, kWash, kCook, kWait };
  struct Entity {
    enum class Kind { kNone, kItem, kPlace, kArea, kArm } kind = Kind::kNone;
    Item item;
    Place place;
    Area area = Area::kStart;
    Arm arm = Arm::kRight;
  };
  const Entity& at(const std::vector<int>& args, std::size_t position) const;
  std::map<std::string, Entity> by_name_;
  std::vector<Schema> schemas_;
  std::vector<Entity> entities_;  // by task object
};

}  // namespace tamp::domains::kitchen
