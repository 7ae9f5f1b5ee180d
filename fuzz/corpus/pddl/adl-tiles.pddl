
(define (domain tiles)
 (:requirements :typing :conditional-effects :disjunctive-preconditions
                :existential-preconditions :universal-preconditions :negative-preconditions
                :action-costs)
 (:types tile)
 (:predicates (painted ?t - tile) (dirty ?t - tile) (next ?a ?b - tile))
 (:functions (total-cost) - number (price ?t - tile) - number)
 (:action paint :parameters (?t - tile)
  :precondition (not (painted ?t))
  :effect (and (painted ?t) (increase (total-cost) (price ?t))
               (forall (?n - tile) (when (and (or (next ?t ?n) (next ?n ?t))
                                              (not (and (painted ?n) (not (dirty ?n)))))
                                         (and (painted ?n) (not (dirty ?n)))))))
 (:action wash :parameters (?t - tile)
  :precondition (dirty ?t)
  :effect (and (increase (total-cost) 1)
               (when (exists (?n - tile) (and (next ?t ?n) (painted ?n))) (not (dirty ?t))))))

;;;; problem

(define (problem tiles-1) (:domain tiles)
 (:objects a b c d e - tile)
 (:init (next a b) (next b c) (next c d) (next d e) (dirty c) (painted c)
        (= (price a) 5) (= (price b) 2) (= (price c) 1) (= (price d) 3) (= (price e) 4))
 (:goal (forall (?t - tile) (and (painted ?t) (not (dirty ?t)))))
 (:metric minimize (total-cost)))
