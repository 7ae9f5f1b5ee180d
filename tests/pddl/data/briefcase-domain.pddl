; Briefcase world: moving the briefcase moves everything in it (forall + when).
(define (domain briefcase)
  (:requirements :strips :typing :conditional-effects :negative-preconditions)
  (:types location portable)
  (:predicates (at-b ?l - location) (at ?p - portable ?l - location) (in ?p - portable))
  (:action move-briefcase
    :parameters (?from ?to - location)
    :precondition (and (at-b ?from) (not (at-b ?to)))
    :effect (and (at-b ?to) (not (at-b ?from))
                 (forall (?p - portable)
                   (when (in ?p) (and (at ?p ?to) (not (at ?p ?from)))))))
  (:action put-in
    :parameters (?p - portable ?l - location)
    :precondition (and (at ?p ?l) (at-b ?l) (not (in ?p)))
    :effect (in ?p))
  (:action take-out
    :parameters (?p - portable)
    :precondition (in ?p)
    :effect (not (in ?p))))
