; Action costs from a static function, negative preconditions and equality.
(define (domain roads)
  (:requirements :strips :typing :action-costs :negative-preconditions :equality)
  (:types city)
  (:predicates (at ?c - city) (road ?a ?b - city) (visited ?c - city))
  (:functions (road-length ?a ?b - city) - number (total-cost) - number)
  (:action drive
    :parameters (?a ?b - city)
    :precondition (and (at ?a) (road ?a ?b) (not (= ?a ?b)) (not (visited ?b)))
    :effect (and (not (at ?a)) (at ?b) (visited ?b)
                 (increase (total-cost) (road-length ?a ?b)))))
