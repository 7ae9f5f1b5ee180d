; Multi-robot clutter (domains/README.md, "PDDL encodings"; docs/multi_clutter.md): two single-arm
; robots face each other across a square table and must grasp several targets. Blocking depends on
; the viewpoint, so geometry gives (blocks ?r ?b ?o): ?b is in the obstacle set of ?o for robot ?r
; (the world's blocking relation); (reach ?r ?o): ?r has a feasible grasp of ?o; (large ?o) /
; (small ?o) as in clutter (the world's cylinders are all small). Each robot keeps its own blocker
; counts; taking an object away decrements the counts of both robots at once (forall/when). Each
; robot stores objects in its own safe space; storing a target is its retrieval. Every action
; costs 1. Task allocation is left to the planner (or made beforehand: a problem per robot).
; (place-blocked ?r): ?r cannot put down what it holds in the configuration the problem starts in
; (its executions found no motion there), so no plan stores it.
(define (domain multi-clutter)
  (:requirements :strips :typing :negative-preconditions :conditional-effects :action-costs)
  (:types robot obj num)
  (:constants n0 - num)
  (:predicates (free ?r - robot) (holding ?r - robot ?o - obj) (on-table ?o - obj)
               (stored ?o - obj) (pushed ?o - obj) (grasped ?o - obj)
               (blocks ?r - robot ?b ?o - obj) (reach ?r - robot ?o - obj) (large ?o - obj)
               (small ?o - obj) (blocker-count ?r - robot ?o - obj ?n - num) (next ?n ?m - num)
               (place-blocked ?r - robot))
  (:functions (total-cost) - number)
  (:action grasp
    :parameters (?r - robot ?o - obj)
    :precondition (and (free ?r) (on-table ?o) (small ?o) (reach ?r ?o) (blocker-count ?r ?o n0))
    :effect (and (holding ?r ?o) (grasped ?o) (not (free ?r)) (not (on-table ?o))
                 (forall (?v - robot ?x - obj ?n ?m - num)
                   (when (and (blocks ?v ?o ?x) (blocker-count ?v ?x ?n) (next ?n ?m))
                     (and (not (blocker-count ?v ?x ?n)) (blocker-count ?v ?x ?m))))
                 (increase (total-cost) 1)))
  (:action push
    :parameters (?r - robot ?o - obj)
    :precondition (and (free ?r) (on-table ?o) (large ?o) (reach ?r ?o) (blocker-count ?r ?o n0))
    :effect (and (pushed ?o) (not (on-table ?o))
                 (forall (?v - robot ?x - obj ?n ?m - num)
                   (when (and (blocks ?v ?o ?x) (blocker-count ?v ?x ?n) (next ?n ?m))
                     (and (not (blocker-count ?v ?x ?n)) (blocker-count ?v ?x ?m))))
                 (increase (total-cost) 1)))
  (:action store
    :parameters (?r - robot ?o - obj)
    :precondition (and (holding ?r ?o) (not (place-blocked ?r)))
    :effect (and (stored ?o) (free ?r) (not (holding ?r ?o)) (increase (total-cost) 1))))
