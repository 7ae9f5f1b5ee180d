#include "tamp/pddl/cost.h"

#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {

CostType parseCostType(const std::string& name) {
  if (name == "normal") return CostType::kNormal;
  if (name == "one") return CostType::kOne;
  if (name == "plusone") return CostType::kPlusOne;
  throw PddlError("unknown cost type '" + name + "'; expected normal, one or plusone");
}

std::string toString(CostType type) {
  switch (type) {
    case CostType::kNormal:
      return "normal";
    case CostType::kOne:
      return "one";
    case CostType::kPlusOne:
      return "plusone";
  }
  return "?";
}

}  // namespace tamp::pddl
