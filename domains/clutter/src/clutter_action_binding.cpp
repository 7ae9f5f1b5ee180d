#include "tamp/domains/clutter/clutter_action_binding.h"

#include <stdexcept>
#include <string>

#include "tamp/domains/pddl_writers/problem_writer.h"

namespace tamp::domains::clutter {

void ClutterActionBinding::prepare(const pddl::GroundTask& task) {
  schemas_.clear();
  for (int s = 0; s < task.numSchemas(); ++s) {
    const std::string& name = task.schemaName(s);
    if (name == "grasp")
      schemas_.push_back(Schema::kGrasp);
    else if (name == "push")
      schemas_.push_back(Schema::kPush);
    else if (name == "hand-over")
      schemas_.push_back(Schema::kHandOver);
    else if (name == "store")
      schemas_.push_back(Schema::kStore);
    else if (name == "release" || name == "check")
      schemas_.push_back(Schema::kBookkeeping);
    else
      throw std::logic_error("clutter PDDL: unexpected action schema " + name);
  }
  objects_.assign(static_cast<std::size_t>(task.numObjects()), Object{});
  for (int o = 0; o < task.numObjects(); ++o) {
    const std::string& name = task.objectName(o);
    Object& object = objects_[static_cast<std::size_t>(o)];
    if (name == pddl_writers::clutterArmName(0))
      object.arm = Arm::kLeft;
    else if (name == pddl_writers::clutterArmName(1))
      object.arm = Arm::kRight;
    else
      object.object = writer_.objectOf(name);
  }
}

ObjectId ClutterActionBinding::objectAt(const std::vector<int>& args, std::size_t position) const {
  const auto& object = objects_.at(static_cast<std::size_t>(args.at(position))).object;
  if (!object) throw std::logic_error("clutter PDDL: an action argument is not an object");
  return *object;
}

Arm ClutterActionBinding::armAt(const std::vector<int>& args, std::size_t position) const {
  const auto& arm = objects_.at(static_cast<std::size_t>(args.at(position))).arm;
  if (!arm) throw std::logic_error("clutter PDDL: an action argument is not an arm");
  return *arm;
}

std::optional<Primitive> ClutterActionBinding::bind(int schema,
                                                    const std::vector<int>& args) const {
  switch (schemas_.at(static_cast<std::size_t>(schema))) {
    case Schema::kGrasp:
      return Primitive{PrimitiveKind::kGrasp, objectAt(args, 1), armAt(args, 0)};
    case Schema::kPush:
      return Primitive{PrimitiveKind::kPush, objectAt(args, 1), armAt(args, 0)};
    case Schema::kHandOver:
      return Primitive{PrimitiveKind::kHandOver, objectAt(args, 0), Arm::kLeft};
    case Schema::kStore:
      return Primitive{PrimitiveKind::kPlaceInStorage, objectAt(args, 0), Arm::kRight};
    case Schema::kBookkeeping:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace tamp::domains::clutter
