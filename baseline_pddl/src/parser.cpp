#include "tamp/pddl/parser.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <unordered_map>

#include "tamp/common/text_file.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/s_expression.h"

namespace tamp::pddl {

bool Domain::hasRequirement(const std::string& r) const {
  // What a declared requirement implies (PDDL 3.1): :adl is the union of the others.
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kImplied = {
      {":adl",
       {":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
        ":quantified-preconditions", ":existential-preconditions", ":universal-preconditions",
        ":conditional-effects"}},
      {":quantified-preconditions", {":existential-preconditions", ":universal-preconditions"}}};
  for (const std::string& declared : requirements) {
    if (declared == r) return true;
    for (const auto& [name, implied] : kImplied)
      if (declared == name && std::find(implied.begin(), implied.end(), r) != implied.end())
        return true;
  }
  return false;
}

std::optional<int> Domain::findType(const std::string& n) const {
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i].name == n) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> Domain::findPredicate(const std::string& n) const {
  for (std::size_t i = 0; i < predicates.size(); ++i)
    if (predicates[i].name == n) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> Domain::findFunction(const std::string& n) const {
  for (std::size_t i = 0; i < functions.size(); ++i)
    if (functions[i].name == n) return static_cast<int>(i);
  return std::nullopt;
}

bool Domain::isSubtype(int type, int ancestor) const {
  // Bounded walk: a cyclic type declaration must not hang the parser.
  for (std::size_t steps = 0; type >= 0 && steps <= types.size(); ++steps) {
    if (type == ancestor) return true;
    type = types[type].parent;
  }
  return false;
}

std::optional<int> Problem::findObject(const std::string& n) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i] == n) return static_cast<int>(i);
  return std::nullopt;
}

namespace {

constexpr std::array<const char*, 11> kSupportedRequirements = {":strips",
                                                                ":typing",
                                                                ":negative-preconditions",
                                                                ":equality",
                                                                ":conditional-effects",
                                                                ":action-costs",
                                                                ":disjunctive-preconditions",
                                                                ":existential-preconditions",
                                                                ":universal-preconditions",
                                                                ":quantified-preconditions",
                                                                ":adl"};

/// (name, variable index) pairs visible at a point of a formula, innermost last.
using Scope = std::vector<std::pair<std::string, int>>;

/// Shared machinery of the domain and problem parsers: positions, expectations, terms, formulas.
class ParserBase {
 public:
  ParserBase(std::string file, const Domain* domain, const ParseOptions& options,
             std::vector<std::string>* warnings)
      : file_(std::move(file)), domain_(domain), options_(options), warnings_(warnings) {}

 protected:
  [[noreturn]] void fail(const SExpression& at, const std::string& message) const {
    throw PddlError(formatLocation(file_, at.line, at.column, message));
  }

  const SExpression& expectList(const SExpression& e, const std::string& what) const {
    if (!e.is_list)
      fail(e, "expected " + what + " (a parenthesised list) but found '" + e.atom + "'");
    return e;
  }

  const std::string& expectName(const SExpression& e, const std::string& what) const {
    if (e.is_list || e.atom.empty()) fail(e, "expected " + what + " but found a list");
    return e.atom;
  }

  /// `(keyword ...)`: the head atom of a list, or "" if the list is empty or starts with a list.
  static std::string head(const SExpression& e) {
    if (!e.is_list || e.children.empty() || e.children[0].is_list) return "";
    return e.children[0].atom;
  }

  void requireFeature(const SExpression& at, const char* requirement,
                      const std::string& what) const {
    if (!domain_->hasRequirement(requirement)) {
      fail(at,
           what + " needs the requirement " + requirement + ", which the domain does not declare");
    }
  }

  /// The one `(define (KIND NAME) ...)` of a file: checks the shape and returns the definition;
  /// `name` receives NAME.
  const SExpression& expectDefinition(const std::vector<SExpression>& top, const std::string& kind,
                                      std::string& name) const {
    if (top.empty())
      throw PddlError(formatLocation(
          file_, 1, 1, "expected '(define (" + kind + " NAME) ...)' but the file is empty"));
    if (top.size() > 1)
      fail(top[1], "expected the end of the file after the " + kind + " definition");
    const SExpression& def = top[0];
    if (head(def) != "define") fail(def, "expected '(define (" + kind + " NAME) ...)'");
    if (def.children.size() < 2 || head(def.children[1]) != kind ||
        def.children[1].children.size() != 2)
      fail(def, "expected '(" + kind + " NAME)' after 'define'");
    name = expectName(def.children[1].children[1], "a " + kind + " name");
    return def;
  }

  /// A non-negative integer atom; `what` completes "expected a non-negative ...".
  template <class Int>
  Int nonNegativeInteger(const SExpression& e, const std::string& what) const {
    Int value = 0;
    const std::string& v = e.atom;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
    if (e.is_list || ec != std::errc() || ptr != v.data() + v.size() || value < 0)
      fail(e, "expected a non-negative " + what + " but found '" + v + "'");
    return value;
  }

  /// The one typed-list scanner (`a b - t c - u d`): calls on_name(element) for each name and
  /// on_type(dash, type_atom, names_since_last_type) for each `- type`. `either` is rejected.
  template <class OnName, class OnType>
  void scanTypedList(const std::vector<SExpression>& items, std::size_t begin, OnName&& on_name,
                     OnType&& on_type) const {
    std::size_t pending = 0;
    for (std::size_t i = begin; i < items.size(); ++i) {
      const SExpression& e = items[i];
      if (!e.is_list && e.atom == "-") {
        if (!domain_->hasRequirement(":typing"))
          fail(e,
               "a type annotation '- type' needs the requirement :typing, which the domain does "
               "not declare");
        if (i + 1 >= items.size()) fail(e, "expected a type name after '-'");
        const SExpression& t = items[++i];
        if (t.is_list) {
          if (head(t) == "either")
            fail(t, "'either' types are not supported; expected a single type name");
          fail(t, "expected a type name after '-'");
        }
        on_type(e, t, pending);
        pending = 0;
        continue;
      }
      on_name(e);
      ++pending;
    }
  }

  /// Typed list of names -> (name, type, position), types resolved against the domain.
  struct TypedName {
    std::string name;
    int type;
    const SExpression* at;
  };
  std::vector<TypedName> parseTypedList(const std::vector<SExpression>& items, std::size_t begin,
                                        const std::string& what) const {
    std::vector<TypedName> out;
    scanTypedList(
        items, begin,
        [&](const SExpression& e) {
          out.push_back({expectName(e, what), 0, &e});
        },
        [&](const SExpression& dash, const SExpression& t, std::size_t pending) {
          const auto type = domain_->findType(t.atom);
          if (!type) fail(t, "unknown type '" + t.atom + "'");
          if (pending == 0) fail(dash, "expected at least one name before '- " + t.atom + "'");
          for (std::size_t k = out.size() - pending; k < out.size(); ++k) out[k].type = *type;
        });
    return out;
  }

  /// A typed list of variables `?x - t ...`; `kind` names them in errors ("variable",
  /// "parameter").
  std::vector<TypedName> parseVariables(const std::vector<SExpression>& items, std::size_t begin,
                                        const std::string& kind) const {
    std::vector<TypedName> vars = parseTypedList(items, begin, "a " + kind);
    for (const TypedName& v : vars)
      if (v.name[0] != '?')
        fail(*v.at, "expected a " + kind + " '?name' but found '" + v.name + "'");
    return vars;
  }

  /// Resolves a term against `scope` and the objects (problem) or constants (domain).
  Term parseTerm(const SExpression& e, const Scope& scope, int expected_type) const {
    if (e.is_list) fail(e, "expected a variable or an object name but found a list");
    if (!e.atom.empty() && e.atom[0] == '?') {
      for (auto it = scope.rbegin(); it != scope.rend(); ++it)
        if (it->first == e.atom) return Term{true, it->second};
      fail(e, "unknown variable '" + e.atom + "'; expected a parameter or a quantified variable");
    }
    std::optional<int> object;
    int object_type = 0;
    if (problem_objects_) {
      if (const auto it = object_index_->find(e.atom); it != object_index_->end()) {
        object = it->second;
        object_type = (*problem_object_types_)[it->second];
      }
    } else {
      for (std::size_t i = 0; i < domain_->constants.size(); ++i)
        if (domain_->constants[i] == e.atom) {
          object = static_cast<int>(i);
          object_type = domain_->constant_types[i];
        }
    }
    if (!object) fail(e, "unknown object or constant '" + e.atom + "'");
    if (expected_type >= 0 && !domain_->isSubtype(object_type, expected_type)) {
      fail(e, "object '" + e.atom + "' has type '" + domain_->types[object_type].name +
                  "' but type '" + domain_->types[expected_type].name + "' was expected");
    }
    return Term{false, *object};
  }

  Literal parseAtomic(const SExpression& e, const Scope& scope, bool negated) const {
    expectList(e, "an atomic formula");
    if (e.children.empty()) fail(e, "expected a predicate name in an atomic formula");
    Literal lit;
    lit.negated = negated;
    const std::string name = expectName(e.children[0], "a predicate name");
    if (name == "=") {
      requireFeature(e.children[0], ":equality", "'='");
      if (e.children.size() != 3) fail(e, "expected exactly two arguments to '='");
      lit.is_equality = true;
      lit.args = {parseTerm(e.children[1], scope, -1), parseTerm(e.children[2], scope, -1)};
      return lit;
    }
    const auto pred = domain_->findPredicate(name);
    if (!pred) fail(e.children[0], "unknown predicate '" + name + "'");
    const Predicate& p = domain_->predicates[*pred];
    if (e.children.size() - 1 != p.parameter_types.size()) {
      fail(e, "predicate '" + name + "' expects " + std::to_string(p.parameter_types.size()) +
                  " argument(s) but got " + std::to_string(e.children.size() - 1));
    }
    lit.predicate = *pred;
    for (std::size_t i = 1; i < e.children.size(); ++i)
      lit.args.push_back(parseTerm(e.children[i], scope, p.parameter_types[i - 1]));
    return lit;
  }

  /// A negative literal in a domain without :negative-preconditions: established planners accept
  /// it, so it is accepted with a warning, unless the options ask for strictness.
  void checkNegativeCondition(const SExpression& at) const {
    if (domain_->hasRequirement(":negative-preconditions")) return;
    const std::string message =
        "a negative condition needs the requirement :negative-preconditions, which the domain "
        "does not declare";
    if (options_.strict || !warnings_) fail(at, message);
    if (warnings_->empty())  // one warning per file is enough to point at the problem
      warnings_->push_back(
          formatLocation(file_, at.line, at.column, "warning: " + message + "; accepted"));
  }

  /// A goal description. `variables` is the table quantified variables are added to.
  Condition parseCondition(const SExpression& e, Scope& scope,
                           std::vector<Variable>& variables) const {
    expectList(e, "a condition");
    Condition c;
    if (e.children.empty()) return c;  // `()` is the empty conjunction
    const std::string h = head(e);
    if (h == "and") {
      for (std::size_t i = 1; i < e.children.size(); ++i)
        c.parts.push_back(parseCondition(e.children[i], scope, variables));
    } else if (h == "not") {
      if (e.children.size() != 2) fail(e, "expected exactly one formula inside 'not'");
      const SExpression& inner = expectList(e.children[1], "an atomic formula inside 'not'");
      const std::string inner_head = head(inner);
      if (inner_head == "and" || inner_head == "not" || inner_head == "or" ||
          inner_head == "imply" || inner_head == "exists" || inner_head == "forall") {
        // `not` over a compound formula is part of :disjunctive-preconditions.
        if (!domain_->hasRequirement(":disjunctive-preconditions"))
          fail(inner, "expected an atomic formula inside 'not'");
        c.kind = Condition::Kind::kNot;
        c.parts.push_back(parseCondition(inner, scope, variables));
        return c;
      }
      if (inner_head != "=") checkNegativeCondition(e.children[0]);
      c.kind = Condition::Kind::kLiteral;
      c.literal = parseAtomic(inner, scope, true);
    } else if (h == "or" || h == "imply") {
      requireFeature(e, ":disjunctive-preconditions", "'" + h + "'");
      if (h == "imply" && e.children.size() != 3) fail(e, "expected '(imply condition condition)'");
      c.kind = h == "or" ? Condition::Kind::kOr : Condition::Kind::kImply;
      for (std::size_t i = 1; i < e.children.size(); ++i)
        c.parts.push_back(parseCondition(e.children[i], scope, variables));
    } else if (h == "exists" || h == "forall") {
      const bool exists = h == "exists";
      requireFeature(e, exists ? ":existential-preconditions" : ":universal-preconditions",
                     "'" + h + "' in a condition");
      if (e.children.size() != 3) fail(e, "expected '(" + h + " (?x - type ...) condition)'");
      expectList(e.children[1], "a variable list after '" + h + "'");
      c.kind = exists ? Condition::Kind::kExists : Condition::Kind::kForall;
      const std::size_t scope_size = scope.size();
      for (const TypedName& v : parseVariables(e.children[1].children, 0, "variable")) {
        scope.push_back({v.name, static_cast<int>(variables.size())});
        c.variables.push_back(static_cast<int>(variables.size()));
        variables.push_back({v.name, v.type});
      }
      c.parts.push_back(parseCondition(e.children[2], scope, variables));
      scope.resize(scope_size);
    } else {
      c.kind = Condition::Kind::kLiteral;
      c.literal = parseAtomic(e, scope, false);
    }
    return c;
  }

  /// Appends the literals of `c` to `out` when it is a conjunction of literals (the core);
  /// false when it needs ADL normalisation.
  static bool flatten(const Condition& c, std::vector<Literal>& out) {
    if (c.kind == Condition::Kind::kLiteral) {
      out.push_back(c.literal);
      return true;
    }
    if (c.kind != Condition::Kind::kAnd) return false;
    for (const Condition& part : c.parts)
      if (!flatten(part, out)) return false;
    return true;
  }

  /// Parses a condition into `core` when it is a conjunction of literals, else into `adl`.
  void parseConditionInto(const SExpression& e, Scope& scope, std::vector<Variable>& variables,
                          std::vector<Literal>& core, std::optional<Condition>& adl) const {
    Condition c = parseCondition(e, scope, variables);
    std::vector<Literal> literals;
    if (flatten(c, literals))
      core.insert(core.end(), literals.begin(), literals.end());
    else
      adl = std::move(c);
  }

  std::string file_;
  const Domain* domain_;
  ParseOptions options_;
  std::vector<std::string>* warnings_;
  const std::vector<std::string>* problem_objects_ = nullptr;
  const std::vector<int>* problem_object_types_ = nullptr;
  /// Problem objects by name: a problem with 10^5 objects names them millions of times.
  const std::unordered_map<std::string, int>* object_index_ = nullptr;
};

class DomainParser : public ParserBase {
 public:
  DomainParser(const std::string& file, const ParseOptions& options)
      : ParserBase(file, &domain_, options, &domain_.warnings) {
    domain_.file = file;
  }

  Domain parse(const std::string& text) {
    const auto top = readSExpressions(text, file_, options_.deadline);
    const SExpression& def = expectDefinition(top, "domain", domain_.name);
    domain_.types.push_back({"object", -1});
    for (std::size_t i = 2; i < def.children.size(); ++i) {
      const SExpression& section =
          expectList(def.children[i], "a domain section such as (:action ...)");
      const std::string h = head(section);
      if (h == ":requirements")
        parseRequirements(section);
      else if (h == ":types")
        parseTypes(section);
      else if (h == ":constants")
        parseConstants(section);
      else if (h == ":predicates")
        parsePredicates(section);
      else if (h == ":functions")
        parseFunctions(section);
      else if (h == ":action")
        parseAction(section);
      else if (h == ":derived")
        fail(section, "':derived' needs :derived-predicates, which is not supported");
      else if (h == ":durative-action")
        fail(section, "':durative-action' needs :durative-actions, which is not supported");
      else
        fail(section,
             "expected a domain section (:requirements, :types, :constants, :predicates, "
             ":functions or :action) but found '" +
                 h + "'");
    }
    return std::move(domain_);
  }

 private:
  void parseRequirements(const SExpression& s) {
    for (std::size_t i = 1; i < s.children.size(); ++i) {
      const std::string& r = expectName(s.children[i], "a requirement");
      if (std::find_if(kSupportedRequirements.begin(), kSupportedRequirements.end(),
                       [&](const char* k) { return r == k; }) == kSupportedRequirements.end()) {
        std::string expected;
        for (const char* k : kSupportedRequirements) expected += std::string(" ") + k;
        fail(s.children[i], "unsupported requirement " + r + "; expected one of" + expected);
      }
      domain_.requirements.push_back(r);
    }
  }

  void parseTypes(const SExpression& s) {
    requireFeature(s.children[0], ":typing", "(:types ...)");
    // Two passes: a parent may be named before it is listed (`truck - vehicle vehicle - object`).
    std::vector<std::pair<const SExpression*, const SExpression*>> decl;  // (name, parent or null)
    scanTypedList(
        s.children, 1,
        [&](const SExpression& e) {
          expectName(e, "a type name");
          decl.push_back({&e, nullptr});
        },
        [&](const SExpression& dash, const SExpression& parent, std::size_t pending) {
          if (pending == 0) fail(dash, "expected at least one type name before '-'");
          for (std::size_t k = decl.size() - pending; k < decl.size(); ++k)
            decl[k].second = &parent;
        });
    auto declare = [&](const std::string& n) {
      if (!domain_.findType(n)) domain_.types.push_back({n, 0});
    };
    for (auto& [n, p] : decl) {
      declare(n->atom);
      if (p) declare(p->atom);
    }
    for (auto& [n, p] : decl) {
      if (n->atom == "object") continue;
      const int t = *domain_.findType(n->atom);
      domain_.types[t].parent = p ? *domain_.findType(p->atom) : 0;
      if (domain_.isSubtype(domain_.types[t].parent, t))
        fail(*n, "type '" + n->atom + "' is its own ancestor");
    }
  }

  void parseConstants(const SExpression& s) {
    for (const TypedName& c : parseTypedList(s.children, 1, "a constant name")) {
      if (std::find(domain_.constants.begin(), domain_.constants.end(), c.name) !=
          domain_.constants.end())
        fail(*c.at, "constant '" + c.name + "' is declared twice");
      domain_.constants.push_back(c.name);
      domain_.constant_types.push_back(c.type);
    }
  }

  void parsePredicates(const SExpression& s) {
    for (std::size_t i = 1; i < s.children.size(); ++i) {
      const SExpression& p = expectList(s.children[i], "a predicate declaration '(name ?x ...)'");
      if (p.children.empty()) fail(p, "expected a predicate name");
      Predicate pred;
      pred.name = expectName(p.children[0], "a predicate name");
      if (domain_.findPredicate(pred.name))
        fail(p.children[0], "predicate '" + pred.name + "' is declared twice");
      for (const TypedName& v : parseVariables(p.children, 1, "variable"))
        pred.parameter_types.push_back(v.type);
      domain_.predicates.push_back(std::move(pred));
    }
  }

  void parseFunctions(const SExpression& s) {
    requireFeature(s.children[0], ":action-costs", "(:functions ...)");
    for (std::size_t i = 1; i < s.children.size(); ++i) {
      const SExpression& e = s.children[i];
      if (!e.is_list) {
        if (e.atom != "-") fail(e, "expected a function declaration '(name ?x ...)'");
        if (i + 1 >= s.children.size() || !s.children[i + 1].isAtom("number"))
          fail(e, "expected 'number' after '-' (only numeric functions are supported)");
        ++i;
        continue;
      }
      if (e.children.empty()) fail(e, "expected a function name");
      Function f;
      f.name = expectName(e.children[0], "a function name");
      for (const TypedName& v : parseTypedList(e.children, 1, "a variable"))
        f.parameter_types.push_back(v.type);
      if (f.name == "total-cost") {
        if (!f.parameter_types.empty()) fail(e, "expected '(total-cost)' without parameters");
        domain_.total_cost_function = static_cast<int>(domain_.functions.size());
      }
      domain_.functions.push_back(std::move(f));
    }
  }

  void parseAction(const SExpression& s) {
    if (s.children.size() < 2) fail(s, "expected an action name after ':action'");
    ActionSchema a;
    a.name = expectName(s.children[1], "an action name");
    for (const ActionSchema& other : domain_.actions)
      if (other.name == a.name) fail(s.children[1], "action '" + a.name + "' is declared twice");
    Scope scope;
    const SExpression* precondition = nullptr;
    const SExpression* effect = nullptr;
    for (std::size_t i = 2; i < s.children.size(); i += 2) {
      const SExpression& key = s.children[i];
      if (i + 1 >= s.children.size()) fail(key, "expected a value after '" + key.atom + "'");
      const SExpression& value = s.children[i + 1];
      if (key.isAtom(":parameters")) {
        expectList(value, "a parameter list");
        for (const TypedName& v : parseVariables(value.children, 0, "parameter")) {
          for (const auto& [n, idx] : scope)
            if (n == v.name) fail(*v.at, "parameter '" + v.name + "' is declared twice");
          scope.push_back({v.name, static_cast<int>(a.variables.size())});
          a.variables.push_back({v.name, v.type});
        }
        a.num_parameters = static_cast<int>(a.variables.size());
      } else if (key.isAtom(":precondition")) {
        precondition = &value;
      } else if (key.isAtom(":effect")) {
        effect = &value;
      } else {
        fail(key, "expected ':parameters', ':precondition' or ':effect' but found '" +
                      (key.is_list ? std::string("a list") : key.atom) + "'");
      }
    }
    if (precondition)
      parseConditionInto(*precondition, scope, a.variables, a.precondition, a.adl_precondition);
    if (effect) parseEffect(*effect, a, scope, {}, {}, nullptr);
    domain_.actions.push_back(std::move(a));
  }

  void parseEffect(const SExpression& e, ActionSchema& a, Scope& scope,
                   const std::vector<int>& quantified, const std::vector<Literal>& condition,
                   const Condition* adl_condition) {
    expectList(e, "an effect");
    if (e.children.empty()) return;
    const std::string h = head(e);
    if (h == "and") {
      for (std::size_t i = 1; i < e.children.size(); ++i)
        parseEffect(e.children[i], a, scope, quantified, condition, adl_condition);
    } else if (h == "forall") {
      requireFeature(e.children[0], ":conditional-effects", "a 'forall' effect");
      if (e.children.size() != 3) fail(e, "expected '(forall (?x - type ...) effect)'");
      expectList(e.children[1], "a variable list after 'forall'");
      const std::size_t scope_size = scope.size();
      std::vector<int> inner = quantified;
      for (const TypedName& v : parseVariables(e.children[1].children, 0, "variable")) {
        scope.push_back({v.name, static_cast<int>(a.variables.size())});
        inner.push_back(static_cast<int>(a.variables.size()));
        a.variables.push_back({v.name, v.type});
      }
      parseEffect(e.children[2], a, scope, inner, condition, adl_condition);
      scope.resize(scope_size);
    } else if (h == "when") {
      requireFeature(e.children[0], ":conditional-effects", "a 'when' effect");
      if (e.children.size() != 3) fail(e, "expected '(when condition effect)'");
      std::vector<Literal> inner = condition;
      std::optional<Condition> adl;
      parseConditionInto(e.children[1], scope, a.variables, inner, adl);
      if (adl && adl_condition) {  // nested `when`s with ADL conditions: their conjunction
        Condition both;
        both.parts = {*adl_condition, std::move(*adl)};
        adl = std::move(both);
      } else if (!adl && adl_condition) {
        adl = *adl_condition;
      }
      parseEffect(e.children[2], a, scope, quantified, inner, adl ? &*adl : nullptr);
    } else if (h == "increase") {
      requireFeature(e.children[0], ":action-costs", "'increase'");
      if (!quantified.empty() || !condition.empty() || adl_condition)
        fail(e,
             "a cost 'increase' under 'when' or 'forall' is not supported; expected it at the top "
             "level");
      if (a.cost) fail(e, "expected at most one '(increase (total-cost) ...)' per action");
      if (e.children.size() != 3 || head(e.children[1]) != "total-cost" ||
          e.children[1].children.size() != 1)
        fail(e, "expected '(increase (total-cost) N)'");
      a.cost = parseCost(e.children[2], scope);
    } else if (h == "decrease" || h == "assign" || h == "scale-up" || h == "scale-down") {
      fail(e, "'" + h + "' needs :numeric-fluents, which is not supported");
    } else if (h == "not") {
      if (e.children.size() != 2) fail(e, "expected exactly one atom inside 'not'");
      addRule(e.children[1], a, scope, quantified, condition, adl_condition, true);
    } else {
      addRule(e, a, scope, quantified, condition, adl_condition, false);
    }
  }

  void addRule(const SExpression& e, ActionSchema& a, const Scope& scope,
               const std::vector<int>& quantified, const std::vector<Literal>& condition,
               const Condition* adl_condition, bool negated) {
    EffectRule rule;
    rule.quantified = quantified;
    rule.condition = condition;
    if (adl_condition) rule.adl_condition = *adl_condition;
    rule.effect = parseAtomic(e, scope, negated);
    if (rule.effect.is_equality) fail(e, "expected an atom in an effect, not '='");
    a.effects.push_back(std::move(rule));
  }

  CostExpression parseCost(const SExpression& e, const Scope& scope) {
    CostExpression c;
    if (!e.is_list) {
      c.constant = nonNegativeInteger<int>(e, "integer cost");
      return c;
    }
    if (e.children.empty()) fail(e, "expected a function term '(name ?x ...)'");
    const std::string name = expectName(e.children[0], "a function name");
    const auto f = domain_.findFunction(name);
    if (!f || *f == domain_.total_cost_function)
      fail(e.children[0], "unknown function '" + name + "'");
    if (e.children.size() - 1 != domain_.functions[*f].parameter_types.size())
      fail(e, "function '" + name + "' expects " +
                  std::to_string(domain_.functions[*f].parameter_types.size()) + " argument(s)");
    c.function = *f;
    for (std::size_t i = 1; i < e.children.size(); ++i)
      c.args.push_back(parseTerm(e.children[i], scope, -1));
    return c;
  }

  Domain domain_;
};

class ProblemParser : public ParserBase {
 public:
  ProblemParser(const std::string& file, const Domain& domain, const ParseOptions& options)
      : ParserBase(file, &domain, options, &problem_.warnings) {
    problem_.file = file;
    problem_.objects = domain.constants;
    problem_.object_types = domain.constant_types;
    problem_objects_ = &problem_.objects;
    problem_object_types_ = &problem_.object_types;
    for (std::size_t i = 0; i < problem_.objects.size(); ++i)
      object_index_by_name_.emplace(problem_.objects[i], static_cast<int>(i));
    object_index_ = &object_index_by_name_;
  }

  Problem parse(const std::string& text) {
    const auto top = readSExpressions(text, file_, options_.deadline);
    const SExpression& def = expectDefinition(top, "problem", problem_.name);
    const SExpression* init = nullptr;
    const SExpression* goal = nullptr;
    for (std::size_t i = 2; i < def.children.size(); ++i) {
      const SExpression& s = expectList(def.children[i], "a problem section such as (:init ...)");
      const std::string h = head(s);
      if (h == ":domain") {
        if (s.children.size() != 2) fail(s, "expected '(:domain NAME)'");
        if (expectName(s.children[1], "a domain name") != domain_->name)
          fail(s.children[1],
               "expected domain '" + domain_->name + "' but found '" + s.children[1].atom + "'");
      } else if (h == ":requirements") {
        for (std::size_t k = 1; k < s.children.size(); ++k)
          if (!domain_->hasRequirement(expectName(s.children[k], "a requirement")))
            fail(s.children[k],
                 "requirement " + s.children[k].atom + " is not declared by the domain");
      } else if (h == ":objects") {
        const std::size_t constants = domain_->constants.size();
        for (const TypedName& o : parseTypedList(s.children, 1, "an object name")) {
          const auto found = object_index_by_name_.find(o.name);
          const std::optional<int> known =
              found == object_index_by_name_.end() ? std::nullopt : std::optional(found->second);
          // Re-listing a domain constant with its own type is common in IPC problems: tolerated.
          if (known && static_cast<std::size_t>(*known) < constants &&
              problem_.object_types[*known] == o.type)
            continue;
          if (known)
            fail(*o.at, "object '" + o.name +
                            "' is declared twice (or is a domain constant of another type)");
          object_index_by_name_.emplace(o.name, static_cast<int>(problem_.objects.size()));
          problem_.objects.push_back(o.name);
          problem_.object_types.push_back(o.type);
        }
      } else if (h == ":init") {
        // Two sections would silently merge (or one would win in other planners): a mistake.
        if (init) fail(s, "a second ':init' section (the first is at " + at(*init) + ")");
        init = &s;
        for (std::size_t k = 1; k < s.children.size(); ++k) {
          if ((k & 0xFFF) == 0 && options_.deadline.expired())
            throw ParseTimeLimit(file_ + ": the time limit passed while reading its ':init' (at " +
                                 at(s.children[k]) + ")");
          parseInit(s.children[k]);
        }
      } else if (h == ":goal") {
        if (goal) fail(s, "a second ':goal' section (the first is at " + at(*goal) + ")");
        goal = &s;
        if (s.children.size() != 2) fail(s, "expected '(:goal condition)'");
        Scope scope;
        parseConditionInto(s.children[1], scope, problem_.goal_variables, problem_.goal,
                           problem_.adl_goal);
      } else if (h == ":metric") {
        if (s.children.size() != 3 || !s.children[1].isAtom("minimize") ||
            head(s.children[2]) != "total-cost")
          fail(s, "expected '(:metric minimize (total-cost))'");
        requireFeature(s.children[0], ":action-costs", "(:metric ...)");
        problem_.minimize_total_cost = true;
      } else {
        fail(s,
             "expected a problem section (:domain, :objects, :init, :goal or :metric) but found '" +
                 h + "'");
      }
    }
    if (!goal) fail(def, "expected a '(:goal ...)' section");
    return std::move(problem_);
  }

 private:
  static std::string at(const SExpression& e) {
    return "line " + std::to_string(e.line) + ", column " + std::to_string(e.column);
  }

  void parseInit(const SExpression& e) {
    expectList(e, "an initial fact");
    const std::string h = head(e);
    if (h == "not")
      fail(e,
           "expected a positive fact in ':init' (the closed-world assumption makes negation "
           "implicit)");
    if (h == "=") {
      if (e.children.size() != 3) fail(e, "expected '(= (function args) number)'");
      const SExpression& term = expectList(e.children[1], "a function term");
      if (term.children.empty()) fail(term, "expected a function name");
      const std::string name = expectName(term.children[0], "a function name");
      const auto f = domain_->findFunction(name);
      if (!f) fail(term.children[0], "unknown function '" + name + "'");
      expectName(e.children[2], "a number");
      const int value = nonNegativeInteger<int>(e.children[2], "integer");
      if (*f == domain_->total_cost_function) return;  // total-cost starts at 0 by definition
      if (term.children.size() - 1 != domain_->functions[*f].parameter_types.size())
        fail(term, "function '" + name + "' expects " +
                       std::to_string(domain_->functions[*f].parameter_types.size()) +
                       " argument(s)");
      NumericFact fact{*f, {}, value};
      for (std::size_t i = 1; i < term.children.size(); ++i)
        fact.objects.push_back(parseTerm(term.children[i], {}, -1).index);
      problem_.numeric_init.push_back(std::move(fact));
      return;
    }
    const Literal lit = parseAtomic(e, {}, false);
    GroundAtomSpec atom{lit.predicate, {}};
    for (const Term& t : lit.args) atom.objects.push_back(t.index);
    problem_.init.push_back(std::move(atom));
  }

  Problem problem_;
  std::unordered_map<std::string, int> object_index_by_name_;
};

}  // namespace

Domain parseDomain(const std::string& text, const std::string& file_name,
                   const ParseOptions& options) {
  return DomainParser(file_name, options).parse(text);
}

Problem parseProblem(const std::string& text, const Domain& domain, const std::string& file_name,
                     const ParseOptions& options) {
  return ProblemParser(file_name, domain, options).parse(text);
}

std::string readTextFile(const std::string& path) {
  try {
    return common::readTextFile(path);
  } catch (const common::FileReadError& e) {
    throw PddlError(e.what());
  }
}

Domain parseDomainFile(const std::string& path, const ParseOptions& options) {
  return parseDomain(readTextFile(path), path, options);
}

Problem parseProblemFile(const std::string& path, const Domain& domain,
                         const ParseOptions& options) {
  return parseProblem(readTextFile(path), domain, path, options);
}

}  // namespace tamp::pddl
