#include "tamp/pddl/parser.h"

#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {
namespace {

using testing::dataPath;

TEST(Parser, ReadsTypedDomainWithConstantsAndHierarchy) {
  const Domain d = parseDomainFile(dataPath("logistics-domain.pddl"));
  EXPECT_EQ(d.name, "logistics");
  EXPECT_EQ(d.actions.size(), 6u);
  const int truck = *d.findType("truck");
  EXPECT_TRUE(d.isSubtype(truck, *d.findType("vehicle")));
  EXPECT_TRUE(d.isSubtype(truck, *d.findType("physobj")));
  EXPECT_FALSE(d.isSubtype(truck, *d.findType("place")));
  const Domain g = parseDomainFile(dataPath("gripper-domain.pddl"));
  ASSERT_EQ(g.constants.size(), 2u);
  EXPECT_EQ(g.constants[0], "left");
}

TEST(Parser, IsCaseInsensitiveAndSkipsComments) {
  const Domain d = parseDomain(
      "; a comment (with an unbalanced paren\n(DEFINE (DOMAIN Tiny) ; more\n"
      " (:REQUIREMENTS :STRIPS) (:PREDICATES (P ?X) (Q))\n"
      " (:ACTION Go :PARAMETERS (?X) :PRECONDITION (P ?x) :EFFECT (q)))",
      "tiny.pddl");
  EXPECT_EQ(d.name, "tiny");
  ASSERT_EQ(d.actions.size(), 1u);
  EXPECT_EQ(d.actions[0].name, "go");
  EXPECT_EQ(d.actions[0].precondition.size(), 1u);
  const Problem p =
      parseProblem("(define (problem X) (:domain TINY) (:objects A) (:init (p a)) (:goal (Q)))", d);
  EXPECT_EQ(p.objects[0], "a");
  EXPECT_EQ(p.goal.size(), 1u);
}

TEST(Parser, FlattensConditionalAndQuantifiedEffects) {
  const Domain d = parseDomainFile(dataPath("briefcase-domain.pddl"));
  const ActionSchema& move = d.actions[0];
  ASSERT_EQ(move.effects.size(), 4u);
  EXPECT_TRUE(move.effects[0].quantified.empty());
  EXPECT_EQ(move.effects[2].quantified.size(), 1u);
  EXPECT_EQ(move.effects[2].condition.size(), 1u);
  EXPECT_TRUE(move.effects[3].effect.negated);
}

TEST(Parser, ReadsActionCostsFromStaticFunctions) {
  const Domain d = parseDomainFile(dataPath("roads-domain.pddl"));
  ASSERT_TRUE(d.actions[0].cost.has_value());
  EXPECT_GE(d.actions[0].cost->function, 0);
  const Problem p = parseProblemFile(dataPath("roads-1.pddl"), d);
  EXPECT_TRUE(p.minimize_total_cost);
  EXPECT_EQ(p.numeric_init.size(), 5u);
}

// ---- one test per error case: each checks the location and what was expected ----

const char* kTinyDomain =
    "(define (domain tiny)\n"
    "  (:requirements :strips :typing)\n"
    "  (:types block)\n"
    "  (:predicates (on ?x ?y - block) (clear ?x - block))\n"
    "  (:action a :parameters (?x - block) :precondition (clear ?x) :effect (not (clear ?x))))\n";

std::string domainError(const std::string& text, const ParseOptions& options = {}) {
  try {
    parseDomain(text, "d.pddl", options);
  } catch (const PddlError& e) {
    return e.what();
  }
  return "no error";
}

std::string problemError(const std::string& text) {
  const Domain d = parseDomain(kTinyDomain, "d.pddl");
  try {
    parseProblem(text, d, "p.pddl");
  } catch (const PddlError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParserErrors, SecondInitOrGoalSectionIsLocated) {
  EXPECT_EQ(problemError("(define (problem p) (:domain tiny) (:objects a - block)\n"
                         " (:init (clear a))\n (:goal (clear a))\n (:init))"),
            "p.pddl:4:2: a second ':init' section (the first is at line 2, column 2)");
  EXPECT_EQ(problemError("(define (problem p) (:domain tiny) (:objects a - block)\n"
                         " (:init (clear a)) (:goal (clear a))\n (:goal (on a a)))"),
            "p.pddl:3:2: a second ':goal' section (the first is at line 2, column 20)");
}

TEST(ParserErrors, MissingCloseParenthesisNamesTheOpening) {
  EXPECT_EQ(domainError("(define (domain x)\n  (:predicates (p)\n"),
            "d.pddl:2:3: unbalanced parenthesis: expected ')' to close this '(' before the end of "
            "the file");
}

TEST(ParserErrors, ExtraCloseParenthesis) {
  EXPECT_EQ(domainError("(define (domain x))\n)"),
            "d.pddl:2:1: unbalanced parenthesis: ')' without a matching '('");
}

TEST(ParserErrors, EmptyFile) {
  EXPECT_EQ(domainError("; nothing\n"),
            "d.pddl:1:1: expected '(define (domain NAME) ...)' but the file is empty");
}

TEST(ParserErrors, UnknownPredicate) {
  EXPECT_EQ(domainError("(define (domain x) (:predicates (p))\n (:action a :parameters () "
                        ":precondition (q) :effect (p)))"),
            "d.pddl:2:43: unknown predicate 'q'");
}

TEST(ParserErrors, WrongArity) {
  EXPECT_EQ(domainError("(define (domain x) (:predicates (p ?a))\n (:action a :parameters (?a) "
                        ":precondition (p ?a ?a) :effect (p ?a)))"),
            "d.pddl:2:44: predicate 'p' expects 1 argument(s) but got 2");
}

TEST(ParserErrors, UnknownType) {
  EXPECT_EQ(domainError("(define (domain x) (:requirements :typing) (:types block)\n (:predicates "
                        "(p ?a - ball)))"),
            "d.pddl:2:23: unknown type 'ball'");
}

TEST(ParserErrors, UnknownVariable) {
  EXPECT_EQ(domainError("(define (domain x) (:predicates (p ?a))\n (:action a :parameters (?a) "
                        ":precondition (p ?b) :effect (p ?a)))"),
            "d.pddl:2:47: unknown variable '?b'; expected a parameter or a quantified variable");
}

TEST(ParserErrors, UnsupportedRequirementIsNamed) {
  for (const char* r :
       {":fluents", ":durative-actions", ":derived-predicates", ":timed-initial-literals"}) {
    const std::string msg =
        domainError(std::string("(define (domain x) (:requirements :strips ") + r + "))");
    EXPECT_NE(msg.find(std::string("unsupported requirement ") + r), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind("d.pddl:1:", 0), 0u) << msg;
  }
}

TEST(ParserErrors, NegativePreconditionWithoutRequirement) {
  const std::string text =
      "(define (domain x) (:predicates (p))\n (:action a :parameters () "
      ":precondition (not (p)) :effect (p))\n (:action b :parameters () "
      ":precondition (not (p)) :effect (p)))";
  // Strict: rejected, as the requirement says.
  ParseOptions strict;
  strict.strict = true;
  EXPECT_EQ(domainError(text, strict),
            "d.pddl:2:43: a negative condition needs the requirement :negative-preconditions, "
            "which the domain does not declare");
  // By default: accepted as established planners do, with one warning that names the place.
  const Domain d = parseDomain(text, "d.pddl");
  ASSERT_EQ(d.actions.size(), 2u);
  EXPECT_TRUE(d.actions[0].precondition.at(0).negated);
  EXPECT_EQ(d.warnings,
            std::vector<std::string>{
                "d.pddl:2:43: warning: a negative condition needs the requirement "
                ":negative-preconditions, which the domain does not declare; accepted"});
  const Domain declared = parseDomain(
      "(define (domain x) (:requirements :negative-preconditions) (:predicates (p))"
      " (:action a :parameters () :precondition (not (p)) :effect (p)))");
  EXPECT_TRUE(declared.warnings.empty());
}

TEST(ParserErrors, EqualityWithoutRequirement) {
  EXPECT_EQ(domainError("(define (domain x) (:predicates (p ?a))\n (:action a :parameters (?a ?b) "
                        ":precondition (= ?a ?b) :effect (p ?a)))"),
            "d.pddl:2:48: '=' needs the requirement :equality, which the domain does not declare");
}

TEST(ParserErrors, ConditionalEffectWithoutRequirement) {
  EXPECT_EQ(domainError("(define (domain x) (:predicates (p))\n (:action a :parameters () :effect "
                        "(when (p) (not (p)))))"),
            "d.pddl:2:37: a 'when' effect needs the requirement :conditional-effects, which the "
            "domain does not declare");
}

TEST(ParserErrors, TypingWithoutRequirement) {
  EXPECT_EQ(domainError("(define (domain x) (:predicates (p ?a - object)))"),
            "d.pddl:1:39: a type annotation '- type' needs the requirement :typing, which the "
            "domain does not declare");
}

TEST(ParserErrors, EitherTypesAreRejected) {
  EXPECT_EQ(domainError("(define (domain x) (:requirements :typing) (:types a b)\n (:predicates (p "
                        "?x - (either a b))))"),
            "d.pddl:2:23: 'either' types are not supported; expected a single type name");
}

TEST(ParserErrors, DisjunctionWithoutRequirementIsRejected) {
  EXPECT_EQ(domainError("(define (domain x) (:predicates (p) (q))\n (:action a :parameters () "
                        ":precondition (or (p) (q)) :effect (p)))"),
            "d.pddl:2:42: 'or' needs the requirement :disjunctive-preconditions, which the domain "
            "does not declare");
}

TEST(ParserErrors, UnknownDomainSection) {
  EXPECT_EQ(domainError("(define (domain x) (:axiom (p)))"),
            "d.pddl:1:20: expected a domain section (:requirements, :types, :constants, "
            ":predicates, :functions or :action) but found ':axiom'");
}

TEST(ParserErrors, UnknownActionKeyword) {
  EXPECT_EQ(domainError("(define (domain x) (:predicates (p))\n (:action a :parameters () :pre (p) "
                        ":effect (p)))"),
            "d.pddl:2:28: expected ':parameters', ':precondition' or ':effect' but found ':pre'");
}

TEST(ParserErrors, UnknownObjectInProblem) {
  EXPECT_EQ(problemError("(define (problem p) (:domain tiny) (:objects b1 - block)\n (:init (clear "
                         "b2)) (:goal (clear b1)))"),
            "p.pddl:2:16: unknown object or constant 'b2'");
}

TEST(ParserErrors, ObjectOfTheWrongType) {
  const Domain d = parseDomain(
      "(define (domain t) (:requirements :typing) (:types block peg) (:predicates (clear ?x - "
      "block)))",
      "d.pddl");
  try {
    parseProblem(
        "(define (problem p) (:domain t) (:objects p1 - peg)\n (:init (clear p1)) (:goal (clear "
        "p1)))",
        d, "p.pddl");
    FAIL() << "no error";
  } catch (const PddlError& e) {
    EXPECT_STREQ(e.what(), "p.pddl:2:16: object 'p1' has type 'peg' but type 'block' was expected");
  }
}

TEST(Parser, ToleratesAConstantRelistedAsObject) {
  const Domain d = parseDomainFile(dataPath("gripper-domain.pddl"));
  const Problem p = parseProblem(
      "(define (problem g) (:domain gripper-typed) (:objects left - gripper rooma - room)"
      " (:init (at-robby rooma)) (:goal (at-robby rooma)))",
      d, "p.pddl");
  EXPECT_EQ(p.objects.size(), 3u);  // left, right, rooma
}

TEST(ParserErrors, ObjectDeclaredTwice) {
  EXPECT_EQ(problemError(
                "(define (problem p) (:domain tiny) (:objects b - block b - block) (:goal (and)))"),
            "p.pddl:1:56: object 'b' is declared twice (or is a domain constant of another type)");
}

TEST(ParserErrors, WrongDomainName) {
  EXPECT_EQ(problemError("(define (problem p) (:domain other) (:goal (and)))"),
            "p.pddl:1:30: expected domain 'tiny' but found 'other'");
}

TEST(ParserErrors, MissingGoal) {
  EXPECT_EQ(problemError("(define (problem p) (:domain tiny) (:init))"),
            "p.pddl:1:1: expected a '(:goal ...)' section");
}

TEST(ParserErrors, NegativeInitialFact) {
  EXPECT_EQ(problemError("(define (problem p) (:domain tiny) (:objects b - block) (:init (not "
                         "(clear b))) (:goal (clear b)))"),
            "p.pddl:1:64: expected a positive fact in ':init' (the closed-world assumption makes "
            "negation implicit)");
}

TEST(ParserErrors, UnreadableFileIsNamed) {
  try {
    parseDomainFile("/nonexistent/domain.pddl");
    FAIL() << "no error";
  } catch (const PddlError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/domain.pddl: cannot open the file for reading: no such file");
  }
  // Would read forever without the regular-file check.
  try {
    parseProblemFile("/dev/zero", Domain{});
    FAIL() << "no error";
  } catch (const PddlError& e) {
    EXPECT_STREQ(e.what(),
                 "/dev/zero: is not a regular file (a device, FIFO or socket), expected a regular "
                 "file");
  }
}

TEST(ParserErrors, DeepNestingIsAnErrorNotAStackOverflow) {
  // Balanced, 100000 deep: rejected by the reader before any recursive code sees it.
  const std::string text = std::string(100000, '(') + std::string(100000, ')');
  EXPECT_EQ(domainError(text), "d.pddl:1:501: expected at most 500 nested parentheses");
  EXPECT_EQ(domainError(std::string(100000, '(')),
            "d.pddl:1:501: expected at most 500 nested parentheses");
}

}  // namespace
}  // namespace tamp::pddl
