#include "tamp/domains/kitchen/kitchen_problem_writer.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "tamp/common/data_dir.h"
#include "tamp/common/stopwatch.h"
#include "tamp/pddl/parser.h"

namespace tamp::domains::kitchen {
namespace {

constexpr Arm kArms[] = {Arm::kLeft, Arm::kRight};
constexpr ItemKind kItemKinds[] = {ItemKind::kCabbage, ItemKind::kRadish, ItemKind::kGlass};

template <class F>
void forEachItem(const KitchenState& s, F&& f) {
  for (ItemKind kind : kItemKinds)
    for (int i = 0; i < s.count(kind); ++i) f(Item{kind, i});
}

const char* typeOf(ItemKind kind) {
  switch (kind) {
    case ItemKind::kCabbage:
      return "cabbage";
    case ItemKind::kRadish:
      return "radish";
    case ItemKind::kGlass:
      break;
  }
  return "glass";
}

// Which item kinds a generic `place` puts where (the world's rules, kitchen_state.h, restricted to
// the places the graph carries items to: radish j's aside pose, and no item back to its home).
bool placeAccepts(const Place& p, const Item& item) {
  switch (p.kind) {
    case PlaceKind::kAside:
      return item == Item{ItemKind::kRadish, p.index};
    case PlaceKind::kStaging:
    case PlaceKind::kMicrowave:
      return item.kind == ItemKind::kCabbage;
    case PlaceKind::kDishwasher:
      return item.kind != ItemKind::kRadish;
    default:
      return false;
  }
}

}  // namespace

std::string pddlName(const Item& item) {
  return toString(item);
}

std::string pddlName(const Place& place) {
  static const char* const kNames[] = {"cabbage-home", "radish-home", "aside",
                                       "staging",      "microwave",   "dishwasher-top",
                                       "glass-home",   "plate",       "cup"};
  const std::string name = kNames[static_cast<int>(place.kind)];
  if (place.kind == PlaceKind::kStaging || place.kind == PlaceKind::kMicrowave) return name;
  return name + "-" + std::to_string(place.index + 1);
}

std::string pddlName(Area area) {
  static const char* const kNames[] = {"start", "working-table", "meal-table", "dishwasher"};
  return kNames[static_cast<int>(area)];
}

std::string kitchenDomainFile() {
  return common::domainsDir() + "/kitchen/pddl/kitchen.pddl";
}

std::string writeKitchenProblem(const KitchenLayout& layout, const KitchenState& s,
                                const KitchenLearned& learned) {
  std::ostringstream objects, init, goal;
  for (ItemKind kind : kItemKinds) {
    if (s.count(kind) == 0) continue;
    for (int i = 0; i < s.count(kind); ++i) objects << " " << pddlName(Item{kind, i});
    objects << " - " << typeOf(kind) << "\n   ";
  }
  forEachPlace(s, [&](const Place& p) { objects << " " << pddlName(p); });
  objects << " - place";

  init << "\n    (base-at " << pddlName(s.base()) << ")";
  for (const Arm arm : kArms) {
    // A hand holding a lost item is neither free nor holding anything the plan can use.
    if (const auto item = s.held(arm)) {
      if (!s.lost(*item)) init << " (holding " << toString(arm) << " " << pddlName(*item) << ")";
    } else {
      init << " (free " << toString(arm) << ")";
    }
  }
  // What execution taught the knowledge base about the configuration now. A `no-motion` fact
  // holds while the places in its place's approach hold what they hold now (kitchen.pddl).
  for (const Area to : learned.no_route)
    init << "\n    (no-route " << pddlName(s.base()) << " " << pddlName(to) << ")";
  std::vector<Place> scoped;
  for (const KitchenLearned::NoMotion& m : learned.no_motion) {
    init << "\n    (" << (m.anywhere ? "no-motion-anywhere " : "no-motion ") << toString(m.arm)
         << " " << pddlName(m.place) << ")";
    if (!m.anywhere && std::find(scoped.begin(), scoped.end(), m.place) == scoped.end())
      scoped.push_back(m.place);
  }
  std::vector<Place> approach;  // the places in the approach to a scoped fact's place
  for (const Place& p : scoped)
    forEachPlace(s, [&](const Place& q) {
      if (!layout.inApproachTo(q, p)) return;
      init << "\n    (approach " << pddlName(q) << " " << pddlName(p) << ")";
      if (std::find(approach.begin(), approach.end(), q) == approach.end()) approach.push_back(q);
    });
  for (const Place& q : approach) {
    // A lost item is at no place for the plan, and its place not empty: neither fact.
    if (const auto item = s.occupant(q)) {
      if (!s.lost(*item)) init << " (was-at " << pddlName(*item) << " " << pddlName(q) << ")";
    } else {
      init << " (was-empty " << pddlName(q) << ")";
    }
  }
  forEachPlace(s, [&](const Place& p) {
    const std::string name = pddlName(p);
    init << "\n    (in-area " << name << " " << pddlName(areaOf(p.kind)) << ")";
    // A lost item is at no place for the plan, and its place is not empty.
    if (const auto item = s.occupant(p)) {
      if (!s.lost(*item)) init << " (at " << pddlName(*item) << " " << name << ")";
    } else {
      init << " (empty " << name << ")";
    }
    for (const Arm arm : kArms)
      if (layout.reaches(arm, p)) init << " (reach " << toString(arm) << " " << name << ")";
    if (p.kind == PlaceKind::kDishwasher) init << " (dishwasher-top " << name << ")";
    if (p.kind == PlaceKind::kMicrowave) init << " (microwave-top " << name << ")";
    if (p.kind == PlaceKind::kPlate)
      init << " (plate " << name << ") (cup-of " << pddlName(Place{PlaceKind::kCup, p.index}) << " "
           << name << ")";
    if ((p.kind == PlaceKind::kPlate || p.kind == PlaceKind::kCup) && s.occupant(p))
      init << " (set " << name << ")";
    if (p.kind == PlaceKind::kRadishHome)
      init << " (home " << pddlName(Item{ItemKind::kRadish, p.index}) << " " << name << ")";
  });
  forEachItem(s, [&](const Item& item) {
    const std::string name = pddlName(item);
    if (item.kind != ItemKind::kRadish && s.washed(item)) init << "\n    (clean " << name << ")";
    forEachPlace(s, [&](const Place& p) {
      if (placeAccepts(p, item)) init << "\n    (accepts " << pddlName(p) << " " << name << ")";
    });
    if (item.kind == ItemKind::kGlass) {
      // Served is final: a glass is picked from its initial pose or the dishwasher only.
      init << "\n    (open " << name << " " << pddlName(Place{PlaceKind::kGlassHome, item.index})
           << ")";
      for (int d = 0; d < kDishwasherPoses; ++d)
        init << " (open " << name << " " << pddlName(Place{PlaceKind::kDishwasher, d}) << ")";
    }
    if (item.kind != ItemKind::kCabbage) return;
    const int c = item.index;
    if (s.cooked(c)) init << "\n    (cooked " << name << ")";
    if (s.cooking(c)) init << "\n    (cooking " << name << ")";
    const Place home{PlaceKind::kCabbageHome, c};
    init << "\n    (open " << name << " staging) (open " << name << " microwave)";
    for (int d = 0; d < kDishwasherPoses; ++d)
      init << " (open " << name << " " << pddlName(Place{PlaceKind::kDishwasher, d}) << ")";
    if (const auto radish = layout.radishInFront(c))
      init << "\n    (behind " << name << " " << pddlName(home) << " "
           << pddlName(Item{ItemKind::kRadish, *radish}) << " "
           << pddlName(Place{PlaceKind::kRadishHome, *radish}) << ")";
    else
      init << " (open " << name << " " << pddlName(home) << ")";
  });
  init << "\n    (= (total-cost) 0)";

  for (int i = 0; i < s.diners(); ++i)
    goal << " (set " << pddlName(Place{PlaceKind::kPlate, i}) << ") (set "
         << pddlName(Place{PlaceKind::kCup, i}) << ")";
  for (int j = 0; j < s.radishes(); ++j)
    goal << "\n    (at " << pddlName(Item{ItemKind::kRadish, j}) << " "
         << pddlName(Place{PlaceKind::kRadishHome, j}) << ")";

  int obstructed = 0;
  for (int c = 0; c < s.diners(); ++c) obstructed += layout.radishInFront(c) ? 1 : 0;
  std::ostringstream out;
  out << "; kitchen: the meal table set for " << s.diners() << ", " << s.radishes() << " radishes, "
      << obstructed << " cabbages behind a radish (seed " << layout.seed()
      << ")\n(define (problem kitchen-" << s.diners() << ")\n  (:domain kitchen)\n  (:objects"
      << objects.str() << ")\n  (:init" << init.str() << ")\n  (:goal (and" << goal.str()
      << "))\n  (:metric minimize (total-cost)))\n";
  return out.str();
}

KitchenProblemWriter::KitchenProblemWriter(const KitchenKnowledgeBase& kb)
    : kb_(kb), domain_(pddl::parseDomainFile(kitchenDomainFile())) {}

std::string KitchenProblemWriter::writeProblem() {
  // Reading the KB's picture is the whole of writing here: the text is written as it is read.
  const ScopedTimer timer(kb_seconds_);
  return writeKitchenProblem(kb_.layout(), kb_.state(), kb_.learnedNow());
}

KitchenActionBinding::KitchenActionBinding(const KitchenState& state) {
  const auto add = [&](const std::string& name, Entity e) { by_name_[name] = e; };
  forEachItem(state, [&](const Item& item) {
    Entity e;
    e.kind = Entity::Kind::kItem;
    e.item = item;
    add(pddlName(item), e);
  });
  forEachPlace(state, [&](const Place& place) {
    Entity e;
    e.kind = Entity::Kind::kPlace;
    e.place = place;
    add(pddlName(place), e);
  });
  for (int a = 0; a < kAreas; ++a) {
    Entity e;
    e.kind = Entity::Kind::kArea;
    e.area = static_cast<Area>(a);
    add(pddlName(e.area), e);
  }
  for (const Arm arm : kArms) {
    Entity e;
    e.kind = Entity::Kind::kArm;
    e.arm = arm;
    add(toString(arm), e);
  }
}

void KitchenActionBinding::prepare(const pddl::GroundTask& task) {
  schemas_.clear();
  for (int s = 0; s < task.numSchemas(); ++s) {
    const std::string& name = task.schemaName(s);
    Schema schema = Schema::kPlace;
    if (name == "navigate") {
      schema = Schema::kNavigate;
    } else if (name == "pick" || name == "pick-cabbage" || name == "pick-cabbage-behind" ||
               name == "move-radish-aside" || name == "pick-radish") {
      schema = Schema::kPick;
    } else if (name == "wash") {
      schema = Schema::kWash;
    } else if (name == "cook") {
      schema = Schema::kCook;
    } else if (name == "wait-cooked") {
      schema = Schema::kWait;
    } else if (name != "place" && name != "serve-cabbage" && name != "serve-glass" &&
               name != "put-radish-back") {
      throw std::logic_error("kitchen PDDL: unexpected action schema " + name);
    }
    schemas_.push_back(schema);
  }
  entities_.assign(static_cast<std::size_t>(task.numObjects()), Entity{});
  for (int o = 0; o < task.numObjects(); ++o)
    if (const auto it = by_name_.find(task.objectName(o)); it != by_name_.end())
      entities_[static_cast<std::size_t>(o)] = it->second;
}

const KitchenActionBinding::Entity& KitchenActionBinding::at(const std::vector<int>& args,
                                                             std::size_t position) const {
  return entities_.at(static_cast<std::size_t>(args.at(position)));
}

std::optional<Primitive> KitchenActionBinding::bind(int schema,
                                                    const std::vector<int>& args) const {
  Primitive p;
  const auto expect = [](const Entity& e, Entity::Kind kind) -> const Entity& {
    if (e.kind != kind) throw std::logic_error("kitchen PDDL: an action argument of a wrong kind");
    return e;
  };
  switch (schemas_.at(static_cast<std::size_t>(schema))) {
    case Schema::kNavigate:
      p.kind = PrimitiveKind::kNavigate;
      p.area = expect(at(args, 1), Entity::Kind::kArea).area;
      return p;
    case Schema::kPick:
      p.kind = PrimitiveKind::kPick;
      p.arm = expect(at(args, 0), Entity::Kind::kArm).arm;
      p.item = expect(at(args, 1), Entity::Kind::kItem).item;
      return p;
    case Schema::kPlace:
      p.kind = PrimitiveKind::kPlace;
      p.arm = expect(at(args, 0), Entity::Kind::kArm).arm;
      p.item = expect(at(args, 1), Entity::Kind::kItem).item;
      // place, serve-cabbage, serve-glass and put-radish-back name the place third.
      p.place = expect(at(args, 2), Entity::Kind::kPlace).place;
      return p;
    case Schema::kWash:
    case Schema::kCook:
    case Schema::kWait:
      p.kind = schemas_[static_cast<std::size_t>(schema)] == Schema::kWash   ? PrimitiveKind::kWash
               : schemas_[static_cast<std::size_t>(schema)] == Schema::kCook ? PrimitiveKind::kCook
                                                                             : PrimitiveKind::kWait;
      p.item = expect(at(args, 0), Entity::Kind::kItem).item;
      return p;
  }
  return std::nullopt;
}

}  // namespace tamp::domains::kitchen
