; Kitchen (domains/README.md, "PDDL encodings"): a PR2-like robot with a mobile base sets the meal
; table for N: each cabbage is taken from the fridge, washed in the dishwasher, cooked in the
; microwave and served; each glass is washed and served. A radish in front of a cabbage in the
; fridge (geometry: (in-front ?r ?c)) must be moved aside first and PUT BACK before the end
; (non-monotonic). Washing and cooking are started, then waited for (non-geometric actions).
; One hand. Every action costs 1.
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :action-costs)
  (:types location item radish - object cabbage glass - item)
  (:constants fridge dishwasher microwave meal-table aside cupboard - location)
  (:predicates (robot-at ?l - location) (hand-free) (holding ?o - object)
               (at ?o - object ?l - location) (in-front ?r - radish ?c - cabbage)
               (blocked ?c - cabbage) (washing ?i - item) (clean ?i - item)
               (cooking ?c - cabbage) (cooked ?c - cabbage))
  (:functions (total-cost) - number)
  (:action navigate
    :parameters (?from ?to - location)
    :precondition (robot-at ?from)
    :effect (and (robot-at ?to) (not (robot-at ?from)) (increase (total-cost) 1)))
  (:action pick
    :parameters (?i - item ?l - location)
    :precondition (and (robot-at ?l) (at ?i ?l) (hand-free) (not (washing ?i))
                       (not (at ?i fridge)))  ; the fridge needs pick-cabbage
    :effect (and (holding ?i) (not (at ?i ?l)) (not (hand-free)) (increase (total-cost) 1)))
  (:action pick-cabbage
    :parameters (?c - cabbage)
    :precondition (and (robot-at fridge) (at ?c fridge) (hand-free) (not (blocked ?c)))
    :effect (and (holding ?c) (not (at ?c fridge)) (not (hand-free)) (increase (total-cost) 1)))
  (:action place
    :parameters (?i - item ?l - location)
    :precondition (and (robot-at ?l) (holding ?i))
    :effect (and (at ?i ?l) (hand-free) (not (holding ?i)) (increase (total-cost) 1)))
  (:action move-radish-aside
    :parameters (?r - radish ?c - cabbage)
    :precondition (and (robot-at fridge) (at ?r fridge) (in-front ?r ?c) (hand-free))
    :effect (and (holding ?r) (not (at ?r fridge)) (not (blocked ?c)) (not (hand-free))
                 (increase (total-cost) 1)))
  (:action put-radish-down
    :parameters (?r - radish)
    :precondition (and (robot-at fridge) (holding ?r))
    :effect (and (at ?r aside) (hand-free) (not (holding ?r)) (increase (total-cost) 1)))
  (:action pick-radish
    :parameters (?r - radish)
    :precondition (and (robot-at fridge) (at ?r aside) (hand-free))
    :effect (and (holding ?r) (not (at ?r aside)) (not (hand-free)) (increase (total-cost) 1)))
  (:action put-radish-back
    :parameters (?r - radish ?c - cabbage)
    :precondition (and (robot-at fridge) (holding ?r) (in-front ?r ?c))
    :effect (and (at ?r fridge) (blocked ?c) (hand-free) (not (holding ?r))
                 (increase (total-cost) 1)))
  (:action start-washing
    :parameters (?i - item)
    :precondition (and (robot-at dishwasher) (at ?i dishwasher) (not (clean ?i)))
    :effect (and (washing ?i) (increase (total-cost) 1)))
  (:action wait-washed
    :parameters (?i - item)
    :precondition (and (robot-at dishwasher) (washing ?i))
    :effect (and (clean ?i) (not (washing ?i)) (increase (total-cost) 1)))
  (:action start-cooking
    :parameters (?c - cabbage)
    :precondition (and (robot-at microwave) (at ?c microwave) (clean ?c))
    :effect (and (cooking ?c) (increase (total-cost) 1)))
  (:action wait-cooked
    :parameters (?c - cabbage)
    :precondition (and (robot-at microwave) (cooking ?c))
    :effect (and (cooked ?c) (not (cooking ?c)) (increase (total-cost) 1))))
