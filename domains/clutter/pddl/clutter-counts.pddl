; Clutter retrieval, blocking encoded in PURE STRIPS with blocker counts (domains/README.md).
; Same objects, geometry facts and costs as clutter-conditional.pddl, but the decrement of a
; blocked object's count is its own zero-cost action `release ?b ?o` once ?b is out of the way
; (cleared ?b), and (blocking ?b ?o) is a fluent that release deletes, so each pair releases once.
; The plans of both encodings correspond one to one (releases aside) and have equal costs.
(define (domain clutter-counts)
  (:requirements :strips :typing :action-costs)
  (:types arm obj num)
  (:constants left right - arm n0 - num)
  (:predicates (free ?a - arm) (holding ?a - arm ?o - obj) (on-table ?o - obj) (stored ?o - obj)
               (pushed ?o - obj) (grasped ?o - obj) (cleared ?o - obj)
               (blocking ?b ?o - obj) (reach ?a - arm ?o - obj) (large ?o - obj) (small ?o - obj)
               (blocker-count ?o - obj ?n - num) (next ?n ?m - num))
  (:functions (total-cost) - number)
  (:action grasp
    :parameters (?a - arm ?o - obj)
    :precondition (and (free ?a) (on-table ?o) (small ?o) (reach ?a ?o) (blocker-count ?o n0))
    :effect (and (holding ?a ?o) (grasped ?o) (cleared ?o) (not (free ?a)) (not (on-table ?o))
                 (increase (total-cost) 1)))
  (:action push
    :parameters (?a - arm ?o - obj)
    :precondition (and (free ?a) (on-table ?o) (large ?o) (reach ?a ?o) (blocker-count ?o n0))
    :effect (and (pushed ?o) (cleared ?o) (not (on-table ?o)) (increase (total-cost) 1)))
  (:action release
    :parameters (?b ?o - obj ?n ?m - num)
    :precondition (and (cleared ?b) (blocking ?b ?o) (blocker-count ?o ?n) (next ?n ?m))
    :effect (and (not (blocking ?b ?o)) (not (blocker-count ?o ?n)) (blocker-count ?o ?m)
                 (increase (total-cost) 0)))
  (:action hand-over
    :parameters (?o - obj)
    :precondition (and (holding left ?o) (free right))
    :effect (and (holding right ?o) (free left) (not (holding left ?o)) (not (free right))
                 (increase (total-cost) 1)))
  (:action store
    :parameters (?o - obj)
    :precondition (holding right ?o)
    :effect (and (stored ?o) (free right) (not (holding right ?o)) (increase (total-cost) 1))))
