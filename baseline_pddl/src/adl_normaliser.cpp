#include "tamp/pddl/adl_normaliser.h"

#include <algorithm>
#include <map>

#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {
namespace {

using Kind = Condition::Kind;

constexpr const char* kGoalAction = "@reach-goal";
constexpr const char* kGoalAtom = "@goal-reached";

/// One disjunct of a disjunctive normal form: a conjunction of literals under existential
/// variables.
struct Disjunct {
  std::vector<Literal> literals;
  std::vector<int> existential;
};

class Normaliser {
 public:
  Normaliser(const Domain& domain, const Problem& problem) : domain_(domain), problem_(problem) {
    objects_of_type_.resize(domain.types.size());
    for (std::size_t o = 0; o < problem.objects.size(); ++o)
      for (std::size_t t = 0; t < domain.types.size(); ++t)
        if (domain.isSubtype(problem.object_types[o], static_cast<int>(t)))
          objects_of_type_[t].push_back(static_cast<int>(o));
  }

  /// DNF of `c` over the variable table `vars` (fresh variables are appended to it). `what`
  /// names the condition in errors.
  std::vector<Disjunct> disjuncts(const Condition& c, std::vector<Variable>& vars,
                                  const std::string& what) {
    what_ = what;
    expanded_literals_ = 0;
    return dnf(expand(nnf(c, false), vars));
  }

 private:
  [[noreturn]] void tooLarge(const std::string& limit) const {
    throw PddlError(problem_.file + ":1:1: normalising " + what_ + " into STRIPS would need " +
                    limit + "; expected a smaller ADL condition");
  }

  /// Negation normal form: no kNot or kImply left, negation only on literals.
  static Condition nnf(const Condition& c, bool negate) {
    Condition r;
    switch (c.kind) {
      case Kind::kLiteral:
        r = c;
        if (negate) r.literal.negated = !r.literal.negated;
        return r;
      case Kind::kNot:
        return nnf(c.parts[0], !negate);
      case Kind::kImply:  // a -> b is (not a) or b; its negation is a and (not b)
        r.kind = negate ? Kind::kAnd : Kind::kOr;
        r.parts = {nnf(c.parts[0], !negate), nnf(c.parts[1], negate)};
        return r;
      case Kind::kAnd:
      case Kind::kOr:
        r.kind = (c.kind == Kind::kAnd) != negate ? Kind::kAnd : Kind::kOr;
        break;
      case Kind::kExists:
      case Kind::kForall:
        r.kind = (c.kind == Kind::kExists) != negate ? Kind::kExists : Kind::kForall;
        r.variables = c.variables;
        break;
    }
    for (const Condition& part : c.parts) r.parts.push_back(nnf(part, negate));
    return r;
  }

  /// `c` with the variables in `sub` replaced; quantifiers inside get fresh variables, so that
  /// two instances of one `forall` body never share a variable.
  static Condition substitute(const Condition& c, std::map<int, Term>& sub,
                              std::vector<Variable>& vars) {
    Condition r;
    r.kind = c.kind;
    if (c.kind == Kind::kLiteral) {
      r.literal = c.literal;
      for (Term& t : r.literal.args)
        if (t.is_variable)
          if (auto it = sub.find(t.index); it != sub.end()) t = it->second;
      return r;
    }
    std::vector<std::pair<int, std::optional<Term>>> saved;
    for (int v : c.variables) {
      const int fresh = static_cast<int>(vars.size());
      vars.push_back(vars[v]);
      const auto it = sub.find(v);
      saved.push_back({v, it == sub.end() ? std::nullopt : std::optional<Term>(it->second)});
      sub[v] = Term{true, fresh};
      r.variables.push_back(fresh);
    }
    for (const Condition& part : c.parts) r.parts.push_back(substitute(part, sub, vars));
    for (const auto& [v, old] : saved) {
      if (old)
        sub[v] = *old;
      else
        sub.erase(v);
    }
    return r;
  }

  /// Replaces every `forall` of an NNF formula by the conjunction of its instances.
  Condition expand(const Condition& c, std::vector<Variable>& vars) {
    if (c.kind == Kind::kLiteral) {
      if (++expanded_literals_ > kMaxExpandedLiterals)
        tooLarge("more than " + std::to_string(kMaxExpandedLiterals) + " literals");
      return c;
    }
    Condition r;
    if (c.kind != Kind::kForall) {
      r.kind = c.kind;
      r.variables = c.variables;
      for (const Condition& part : c.parts) r.parts.push_back(expand(part, vars));
      return r;
    }
    r.kind = Kind::kAnd;
    std::vector<std::size_t> choice(c.variables.size(), 0);
    for (int v : c.variables)
      if (objects_of_type_[vars[v].type].empty()) return r;  // vacuously true
    for (;;) {
      std::map<int, Term> sub;
      for (std::size_t k = 0; k < c.variables.size(); ++k)
        sub[c.variables[k]] = Term{false, objects_of_type_[vars[c.variables[k]].type][choice[k]]};
      r.parts.push_back(expand(substitute(c.parts[0], sub, vars), vars));
      std::size_t k = 0;
      for (; k < choice.size(); ++k) {
        if (++choice[k] < objects_of_type_[vars[c.variables[k]].type].size()) break;
        choice[k] = 0;
      }
      if (k == choice.size()) return r;
    }
  }

  /// Disjunctive normal form of an NNF formula without `forall`.
  std::vector<Disjunct> dnf(const Condition& c) const {
    switch (c.kind) {
      case Kind::kLiteral:
        return {Disjunct{{c.literal}, {}}};
      case Kind::kOr: {
        std::vector<Disjunct> out;
        for (const Condition& part : c.parts)
          for (Disjunct& d : dnf(part)) {
            out.push_back(std::move(d));
            if (out.size() > kMaxDisjuncts)
              tooLarge("more than " + std::to_string(kMaxDisjuncts) + " disjuncts");
          }
        return out;
      }
      case Kind::kExists: {
        std::vector<Disjunct> out = dnf(c.parts[0]);
        for (Disjunct& d : out)
          d.existential.insert(d.existential.begin(), c.variables.begin(), c.variables.end());
        return out;
      }
      default: {  // kAnd: the product of its parts' disjuncts
        std::vector<Disjunct> out{Disjunct{}};
        for (const Condition& part : c.parts) {
          std::vector<Disjunct> right = dnf(part);
          if (right.size() == 1) {
            // The common case (a literal, or a conjunction): extend every disjunct in place, so
            // that a long conjunction costs linear, not quadratic, time.
            std::size_t literals = 0;
            for (Disjunct& d : out) {
              d.literals.insert(d.literals.end(), right[0].literals.begin(),
                                right[0].literals.end());
              d.existential.insert(d.existential.end(), right[0].existential.begin(),
                                   right[0].existential.end());
              literals += d.literals.size();
            }
            if (literals > kMaxExpandedLiterals)
              tooLarge("more than " + std::to_string(kMaxExpandedLiterals) + " literals");
            continue;
          }
          std::vector<Disjunct> product;
          std::size_t literals = 0;
          for (const Disjunct& l : out)
            for (const Disjunct& r : right) {
              // Each disjunct copies its conjuncts' literals: bound the total, not only the count.
              literals += l.literals.size() + r.literals.size();
              if (literals > kMaxExpandedLiterals)
                tooLarge("more than " + std::to_string(kMaxExpandedLiterals) + " literals");
              Disjunct d = l;
              d.literals.insert(d.literals.end(), r.literals.begin(), r.literals.end());
              d.existential.insert(d.existential.end(), r.existential.begin(), r.existential.end());
              product.push_back(std::move(d));
              if (product.size() > kMaxDisjuncts)
                tooLarge("more than " + std::to_string(kMaxDisjuncts) + " disjuncts");
            }
          out = std::move(product);
        }
        return out;
      }
    }
  }

  const Domain& domain_;
  const Problem& problem_;
  std::vector<std::vector<int>> objects_of_type_;
  std::string what_;
  std::size_t expanded_literals_ = 0;
};

void remapTerms(std::vector<Term>& terms, const std::vector<int>& new_index) {
  for (Term& t : terms)
    if (t.is_variable) t.index = new_index[t.index];
}

void remapLiterals(std::vector<Literal>& literals, const std::vector<int>& new_index) {
  for (Literal& l : literals) remapTerms(l.args, new_index);
}

/// Reorders the schema's variables so that `first` (after the parameters) are bound with the
/// parameters, and sets num_parameters to match.
void bindWithParameters(ActionSchema& a, const std::vector<int>& first) {
  const int params = a.num_parameters;
  std::vector<int> order;
  for (int v = 0; v < params; ++v) order.push_back(v);
  for (int v : first) order.push_back(v);
  std::vector<char> placed(a.variables.size(), 0);
  for (int v : order) placed[v] = 1;
  for (std::size_t v = 0; v < a.variables.size(); ++v)
    if (!placed[v]) order.push_back(static_cast<int>(v));
  std::vector<int> new_index(a.variables.size());
  std::vector<Variable> variables;
  for (std::size_t k = 0; k < order.size(); ++k) {
    new_index[order[k]] = static_cast<int>(k);
    variables.push_back(a.variables[order[k]]);
  }
  a.variables = std::move(variables);
  remapLiterals(a.precondition, new_index);
  for (EffectRule& r : a.effects) {
    for (int& q : r.quantified) q = new_index[q];
    remapLiterals(r.condition, new_index);
    remapTerms(r.effect.args, new_index);
  }
  if (a.cost) remapTerms(a.cost->args, new_index);
  a.num_named_parameters = a.num_named_parameters < 0 ? params : a.num_named_parameters;
  a.num_parameters = params + static_cast<int>(first.size());
}

}  // namespace

bool needsAdlNormalisation(const Domain& domain, const Problem& problem) {
  if (problem.adl_goal) return true;
  for (const ActionSchema& a : domain.actions) {
    if (a.adl_precondition) return true;
    for (const EffectRule& r : a.effects)
      if (r.adl_condition) return true;
  }
  return false;
}

NormalisedTask normaliseAdl(const Domain& domain, const Problem& problem) {
  NormalisedTask out{domain, problem};
  Normaliser normaliser(domain, problem);
  out.domain.actions.clear();
  for (const ActionSchema& original : domain.actions) {
    ActionSchema a = original;
    const std::string what = "the conditions of action '" + a.name + "'";
    std::vector<EffectRule> effects;
    for (const EffectRule& r : a.effects) {
      if (!r.adl_condition) {
        effects.push_back(r);
        continue;
      }
      for (const Disjunct& d : normaliser.disjuncts(*r.adl_condition, a.variables, what)) {
        EffectRule rule = r;
        rule.adl_condition.reset();
        rule.condition.insert(rule.condition.end(), d.literals.begin(), d.literals.end());
        rule.quantified.insert(rule.quantified.end(), d.existential.begin(), d.existential.end());
        effects.push_back(std::move(rule));
      }
    }
    a.effects = std::move(effects);
    if (!a.adl_precondition) {
      out.domain.actions.push_back(std::move(a));
      continue;
    }
    const Condition precondition = *a.adl_precondition;
    a.adl_precondition.reset();
    const std::vector<Disjunct> ds = normaliser.disjuncts(precondition, a.variables, what);
    for (const Disjunct& d : ds) {
      ActionSchema split = a;
      split.precondition.insert(split.precondition.end(), d.literals.begin(), d.literals.end());
      bindWithParameters(split, d.existential);
      out.domain.actions.push_back(std::move(split));
    }
  }

  if (problem.adl_goal) {
    std::vector<Variable> vars = problem.goal_variables;
    const std::vector<Disjunct> ds = normaliser.disjuncts(*problem.adl_goal, vars, "the goal");
    out.problem.adl_goal.reset();
    if (ds.size() == 1 && ds[0].existential.empty()) {
      out.problem.goal.insert(out.problem.goal.end(), ds[0].literals.begin(), ds[0].literals.end());
    } else {
      // A goal atom that only the auxiliary actions achieve; with no disjunct (a goal that is
      // false by construction) nothing achieves it and the task is unsolvable, as it should be.
      const int atom = static_cast<int>(out.domain.predicates.size());
      out.domain.predicates.push_back({kGoalAtom, {}});
      for (const Disjunct& d : ds) {
        ActionSchema g;
        g.name = kGoalAction;
        g.auxiliary = true;
        g.variables = vars;
        g.num_named_parameters = 0;
        g.precondition = problem.goal;
        g.precondition.insert(g.precondition.end(), d.literals.begin(), d.literals.end());
        EffectRule reach;
        reach.effect.predicate = atom;
        g.effects.push_back(std::move(reach));
        bindWithParameters(g, d.existential);
        out.domain.actions.push_back(std::move(g));
      }
      Literal reached;
      reached.predicate = atom;
      out.problem.goal = {reached};
    }
    out.problem.goal_variables.clear();
  }
  return out;
}

bool isAuxiliaryOperator(const std::string& operator_name) {
  return operator_name.rfind(std::string("(") + kGoalAction, 0) == 0;
}

}  // namespace tamp::pddl
