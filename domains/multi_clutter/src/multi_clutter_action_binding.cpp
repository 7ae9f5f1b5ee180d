#include "tamp/domains/multi_clutter/multi_clutter_action_binding.h"

#include <stdexcept>
#include <string>

namespace tamp::domains::multi_clutter {

void MultiClutterActionBinding::prepare(const pddl::GroundTask& task) {
  schemas_.clear();
  for (int s = 0; s < task.numSchemas(); ++s) {
    const std::string& name = task.schemaName(s);
    if (name == "grasp")
      schemas_.push_back(Schema::kGrasp);
    else if (name == "store")
      schemas_.push_back(Schema::kStore);
    else if (name == "push")
      schemas_.push_back(Schema::kPush);
    else
      throw std::logic_error("multi_clutter PDDL: unexpected action schema " + name);
  }
  objects_.assign(static_cast<std::size_t>(task.numObjects()), Object{});
  for (int o = 0; o < task.numObjects(); ++o) {
    const std::string& name = task.objectName(o);
    Object& object = objects_[static_cast<std::size_t>(o)];
    for (RobotId r = 0; r < instance_.numRobots(); ++r)
      if (name == instance_.scene().robots[r].name) object.robot = r;
    if (!object.robot) object.object = writer_.objectOf(name);
  }
}

const MultiClutterActionBinding::Object& MultiClutterActionBinding::at(const std::vector<int>& args,
                                                                       std::size_t position) const {
  return objects_.at(static_cast<std::size_t>(args.at(position)));
}

std::optional<Primitive> MultiClutterActionBinding::bind(int schema,
                                                         const std::vector<int>& args) const {
  const auto robot = at(args, 0).robot;
  const auto object = at(args, 1).object;
  if (!robot || !object)
    throw std::logic_error("multi_clutter PDDL: an action's arguments are not a robot and object");
  switch (schemas_.at(static_cast<std::size_t>(schema))) {
    case Schema::kGrasp:
      return Primitive{Primitive::Kind::kGrasp, *object, *robot};
    case Schema::kStore:
      return Primitive{
          instance_.isTarget(*object) ? Primitive::Kind::kRetrieve : Primitive::Kind::kStore,
          *object, *robot};
    case Schema::kPush:
      throw std::logic_error("multi_clutter PDDL: a plan pushes, but no object is large");
  }
  return std::nullopt;
}

}  // namespace tamp::domains::multi_clutter
