; Clutter retrieval, blocking encoded with CONDITIONAL EFFECTS (domains/README.md, "PDDL encodings").
; A dual-arm robot must grasp the target on a cluttered table with side grasps only. Geometry gives
; three static relations: (blocks ?b ?o) = ?b stands in the way of every side grasp of ?o,
; (reach ?a ?o) = arm ?a can reach ?o, (large ?o) = too large to grasp, can only be pushed aside
; (small ?o: graspable).
; Each object counts its remaining blockers (blocker-count ?o ?n) over number objects n0..nK
; (next ?n ?m: m = n - 1). Taking an object out of the way decrements, in the same action, the
; count of every object it blocked: a forall/when effect. Storage is by the right arm, so the left
; arm hands over before storing. Every action costs 1.
(define (domain clutter-conditional)
  (:requirements :strips :typing :conditional-effects :action-costs)
  (:types arm obj num)
  (:constants left right - arm n0 - num)
  (:predicates (free ?a - arm) (holding ?a - arm ?o - obj) (on-table ?o - obj) (stored ?o - obj)
               (pushed ?o - obj) (grasped ?o - obj)
               (blocks ?b ?o - obj) (reach ?a - arm ?o - obj) (large ?o - obj) (small ?o - obj)
               (blocker-count ?o - obj ?n - num) (next ?n ?m - num))
  (:functions (total-cost) - number)
  (:action grasp
    :parameters (?a - arm ?o - obj)
    :precondition (and (free ?a) (on-table ?o) (small ?o) (reach ?a ?o) (blocker-count ?o n0))
    :effect (and (holding ?a ?o) (grasped ?o) (not (free ?a)) (not (on-table ?o))
                 (forall (?x - obj ?n ?m - num)
                   (when (and (blocks ?o ?x) (blocker-count ?x ?n) (next ?n ?m))
                     (and (not (blocker-count ?x ?n)) (blocker-count ?x ?m))))
                 (increase (total-cost) 1)))
  (:action push
    :parameters (?a - arm ?o - obj)
    :precondition (and (free ?a) (on-table ?o) (large ?o) (reach ?a ?o) (blocker-count ?o n0))
    :effect (and (pushed ?o) (not (on-table ?o))
                 (forall (?x - obj ?n ?m - num)
                   (when (and (blocks ?o ?x) (blocker-count ?x ?n) (next ?n ?m))
                     (and (not (blocker-count ?x ?n)) (blocker-count ?x ?m))))
                 (increase (total-cost) 1)))
  (:action hand-over
    :parameters (?o - obj)
    :precondition (and (holding left ?o) (free right))
    :effect (and (holding right ?o) (free left) (not (holding left ?o)) (not (free right))
                 (increase (total-cost) 1)))
  (:action store
    :parameters (?o - obj)
    :precondition (holding right ?o)
    :effect (and (stored ?o) (free right) (not (holding right ?o)) (increase (total-cost) 1))))
