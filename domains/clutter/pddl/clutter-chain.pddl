; Clutter retrieval, blocking encoded in PURE STRIPS as a CHAIN of named blockers per object
; (domains/README.md). Same geometry facts and costs as the other clutter encodings, but each
; object's blockers are numbered: (nth-blocker ?o ?n ?b) = ?b is checked when ?o's count goes from
; ?n to ?n - 1, and the zero-cost `check` needs that very blocker gone. Unlike the anonymous counts
; of clutter-conditional / clutter-counts, the delete relaxation keeps which blocker must go, so
; h_FF and LM-cut see every blocker (they see only one with anonymous counts).
(define (domain clutter-chain)
  (:requirements :strips :typing :action-costs)
  (:types arm obj num)
  (:constants left right - arm n0 - num)
  (:predicates (free ?a - arm) (holding ?a - arm ?o - obj) (on-table ?o - obj) (stored ?o - obj)
               (pushed ?o - obj) (grasped ?o - obj) (gone ?o - obj)
               (nth-blocker ?o - obj ?n - num ?b - obj) (reach ?a - arm ?o - obj) (large ?o - obj)
               (small ?o - obj) (blocker-count ?o - obj ?n - num) (next ?n ?m - num))
  (:functions (total-cost) - number)
  (:action grasp
    :parameters (?a - arm ?o - obj)
    :precondition (and (free ?a) (on-table ?o) (small ?o) (reach ?a ?o) (blocker-count ?o n0))
    :effect (and (holding ?a ?o) (grasped ?o) (gone ?o) (not (free ?a)) (not (on-table ?o))
                 (increase (total-cost) 1)))
  (:action push
    :parameters (?a - arm ?o - obj)
    :precondition (and (free ?a) (on-table ?o) (large ?o) (reach ?a ?o) (blocker-count ?o n0))
    :effect (and (pushed ?o) (gone ?o) (not (on-table ?o)) (increase (total-cost) 1)))
  (:action check
    :parameters (?o ?b - obj ?n ?m - num)
    :precondition (and (blocker-count ?o ?n) (nth-blocker ?o ?n ?b) (next ?n ?m) (gone ?b))
    :effect (and (not (blocker-count ?o ?n)) (blocker-count ?o ?m) (increase (total-cost) 0)))
  (:action hand-over
    :parameters (?o - obj)
    :precondition (and (holding left ?o) (free right))
    :effect (and (holding right ?o) (free left) (not (holding left ?o)) (not (free right))
                 (increase (total-cost) 1)))
  (:action store
    :parameters (?o - obj)
    :precondition (holding right ?o)
    :effect (and (stored ?o) (free right) (not (holding right ?o)) (increase (total-cost) 1))))
