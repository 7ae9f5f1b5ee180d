; Kitchen (paper 6.1.3; docs/kitchen.md): a PR2 with two arms and a mobile base sets the meal
; table for k diners. Its base stands at one area at a time (start, working table, meal table,
; dishwasher); either arm picks from and places on the places of that area it reaches. Each
; cabbage is washed (on the dishwasher), cooked (on the microwave) and served on a plate; each
; glass is washed and put in the cup pose next to a set plate. A radish in front of a cabbage
; (geometry: (behind ?c ?p ?r ?rp)) must leave its initial pose before the cabbage can be
; picked, and every radish must end at its initial pose (non-monotonic). Costs are simulated seconds: pick
; and place 3, navigation 5, wash 30 (the robot waits by the dishwasher), cook 1 (starting the
; microwave) and wait-cooked 60 (the cooking time: a sequential plan cannot overlap it with other
; work, so it is charged whole). What execution taught the knowledge base (a primitive that failed
; repeatedly where the robot stands now) comes as (no-motion ?arm ?place): that arm neither picks
; from nor places on that place while every place in its approach, (approach ?q ?place), holds
; what it held when the problem was written (was-at, was-empty); (no-motion-anywhere ?arm
; ?place): nor in any configuration; and (no-route ?from ?to): the base does not drive there.
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :equality :action-costs
                 :disjunctive-preconditions :existential-preconditions)
  (:types arm area place item - object dish radish - item cabbage glass - dish)
  (:constants left right - arm start working-table meal-table dishwasher - area)
  (:predicates (base-at ?a - area) (in-area ?p - place ?a - area)
               (free ?h - arm) (holding ?h - arm ?i - item)
               (at ?i - item ?p - place) (empty ?p - place) (reach ?h - arm ?p - place)
               (accepts ?p - place ?i - item)      ; staging, microwave, dishwasher, aside, homes
               (open ?d - dish ?p - place)         ; d can be picked from p (no radish in front)
               ; c at its initial pose p is behind radish r whose initial pose is rp
               (behind ?c - cabbage ?p - place ?r - radish ?rp - place)
               (home ?r - radish ?p - place)       ; r's initial pose
               (dishwasher-top ?p - place) (microwave-top ?p - place)
               (plate ?p - place) (cup-of ?cup - place ?plate - place) (set ?p - place)
               (clean ?d - dish) (cooking ?c - cabbage) (cooked ?c - cabbage)
               (no-motion ?h - arm ?p - place) (no-motion-anywhere ?h - arm ?p - place)
               (approach ?q - place ?p - place)    ; what stands on q is in the way to p
               (was-at ?i - item ?p - place) (was-empty ?p - place)  ; when the problem was written
               (no-route ?from ?to - area))
  (:functions (total-cost) - number)
  (:action navigate
    :parameters (?from ?to - area)
    :precondition (and (base-at ?from) (not (= ?from ?to)) (not (no-route ?from ?to)))
    :effect (and (base-at ?to) (not (base-at ?from)) (increase (total-cost) 5)))
  (:action pick
    :parameters (?h - arm ?g - glass ?p - place ?a - area)
    :precondition (and (free ?h) (at ?g ?p) (open ?g ?p) (in-area ?p ?a) (base-at ?a) (reach ?h ?p)
                       (not (no-motion-anywhere ?h ?p))
                       (or (not (no-motion ?h ?p))
                           (exists (?aq - place) (and (no-motion ?h ?p) (approach ?aq ?p)
                                                      (was-empty ?aq) (not (empty ?aq))))
                           (exists (?aq - place ?ai - item)
                             (and (no-motion ?h ?p) (approach ?aq ?p) (was-at ?ai ?aq)
                                  (not (at ?ai ?aq))))))
    :effect (and (holding ?h ?g) (not (free ?h)) (not (at ?g ?p)) (empty ?p)
                 (increase (total-cost) 3)))
  (:action pick-cabbage
    :parameters (?h - arm ?c - cabbage ?p - place ?a - area)
    :precondition (and (free ?h) (at ?c ?p) (in-area ?p ?a) (base-at ?a) (reach ?h ?p)
                       (not (no-motion-anywhere ?h ?p))
                       (or (not (no-motion ?h ?p))
                           (exists (?aq - place) (and (no-motion ?h ?p) (approach ?aq ?p)
                                                      (was-empty ?aq) (not (empty ?aq))))
                           (exists (?aq - place ?ai - item)
                             (and (no-motion ?h ?p) (approach ?aq ?p) (was-at ?ai ?aq)
                                  (not (at ?ai ?aq)))))
                       (open ?c ?p) (not (cooking ?c)))
    :effect (and (holding ?h ?c) (not (free ?h)) (not (at ?c ?p)) (empty ?p)
                 (increase (total-cost) 3)))
  (:action pick-cabbage-behind
    :parameters (?h - arm ?c - cabbage ?p - place ?a - area ?r - radish ?rp - place)
    :precondition (and (free ?h) (at ?c ?p) (in-area ?p ?a) (base-at ?a) (reach ?h ?p)
                       (not (no-motion-anywhere ?h ?p))
                       (or (not (no-motion ?h ?p))
                           (exists (?aq - place) (and (no-motion ?h ?p) (approach ?aq ?p)
                                                      (was-empty ?aq) (not (empty ?aq))))
                           (exists (?aq - place ?ai - item)
                             (and (no-motion ?h ?p) (approach ?aq ?p) (was-at ?ai ?aq)
                                  (not (at ?ai ?aq)))))
                       (behind ?c ?p ?r ?rp) (empty ?rp))
    :effect (and (holding ?h ?c) (not (free ?h)) (not (at ?c ?p)) (empty ?p)
                 (increase (total-cost) 3)))
  (:action move-radish-aside
    :parameters (?h - arm ?r - radish ?p - place)
    :precondition (and (free ?h) (at ?r ?p) (home ?r ?p) (base-at working-table) (reach ?h ?p)
                       (not (no-motion-anywhere ?h ?p))
                       (or (not (no-motion ?h ?p))
                           (exists (?aq - place) (and (no-motion ?h ?p) (approach ?aq ?p)
                                                      (was-empty ?aq) (not (empty ?aq))))
                           (exists (?aq - place ?ai - item)
                             (and (no-motion ?h ?p) (approach ?aq ?p) (was-at ?ai ?aq)
                                  (not (at ?ai ?aq))))))
    :effect (and (holding ?h ?r) (not (free ?h)) (not (at ?r ?p)) (empty ?p)
                 (increase (total-cost) 3)))
  (:action pick-radish
    :parameters (?h - arm ?r - radish ?p - place)
    :precondition (and (free ?h) (at ?r ?p) (not (home ?r ?p)) (base-at working-table)
                       (reach ?h ?p) (not (no-motion-anywhere ?h ?p))
                       (or (not (no-motion ?h ?p))
                           (exists (?aq - place) (and (no-motion ?h ?p) (approach ?aq ?p)
                                                      (was-empty ?aq) (not (empty ?aq))))
                           (exists (?aq - place ?ai - item)
                             (and (no-motion ?h ?p) (approach ?aq ?p) (was-at ?ai ?aq)
                                  (not (at ?ai ?aq))))))
    :effect (and (holding ?h ?r) (not (free ?h)) (not (at ?r ?p)) (empty ?p)
                 (increase (total-cost) 3)))
  (:action put-radish-back
    :parameters (?h - arm ?r - radish ?p - place)
    :precondition (and (holding ?h ?r) (home ?r ?p) (empty ?p) (base-at working-table)
                       (reach ?h ?p) (not (no-motion-anywhere ?h ?p))
                       (or (not (no-motion ?h ?p))
                           (exists (?aq - place) (and (no-motion ?h ?p) (approach ?aq ?p)
                                                      (was-empty ?aq) (not (empty ?aq))))
                           (exists (?aq - place ?ai - item)
                             (and (no-motion ?h ?p) (approach ?aq ?p) (was-at ?ai ?aq)
                                  (not (at ?ai ?aq))))))
    :effect (and (at ?r ?p) (not (empty ?p)) (free ?h) (not (holding ?h ?r))
                 (increase (total-cost) 3)))
  (:action place
    :parameters (?h - arm ?i - item ?p - place ?a - area)
    :precondition (and (holding ?h ?i) (empty ?p) (accepts ?p ?i) (in-area ?p ?a) (base-at ?a)
                       (reach ?h ?p) (not (no-motion-anywhere ?h ?p))
                       (or (not (no-motion ?h ?p))
                           (exists (?aq - place) (and (no-motion ?h ?p) (approach ?aq ?p)
                                                      (was-empty ?aq) (not (empty ?aq))))
                           (exists (?aq - place ?ai - item)
                             (and (no-motion ?h ?p) (approach ?aq ?p) (was-at ?ai ?aq)
                                  (not (at ?ai ?aq))))))
    :effect (and (at ?i ?p) (not (empty ?p)) (free ?h) (not (holding ?h ?i))
                 (increase (total-cost) 3)))
  (:action serve-cabbage
    :parameters (?h - arm ?c - cabbage ?p - place)
    :precondition (and (holding ?h ?c) (cooked ?c) (plate ?p) (empty ?p) (base-at meal-table)
                       (reach ?h ?p) (not (no-motion-anywhere ?h ?p))
                       (or (not (no-motion ?h ?p))
                           (exists (?aq - place) (and (no-motion ?h ?p) (approach ?aq ?p)
                                                      (was-empty ?aq) (not (empty ?aq))))
                           (exists (?aq - place ?ai - item)
                             (and (no-motion ?h ?p) (approach ?aq ?p) (was-at ?ai ?aq)
                                  (not (at ?ai ?aq))))))
    :effect (and (at ?c ?p) (not (empty ?p)) (set ?p) (free ?h) (not (holding ?h ?c))
                 (increase (total-cost) 3)))
  (:action serve-glass
    :parameters (?h - arm ?g - glass ?cup - place ?plate - place)
    :precondition (and (holding ?h ?g) (clean ?g) (cup-of ?cup ?plate) (set ?plate) (empty ?cup)
                       (base-at meal-table) (reach ?h ?cup) (not (no-motion-anywhere ?h ?cup))
                       (or (not (no-motion ?h ?cup))
                           (exists (?aq - place) (and (no-motion ?h ?cup) (approach ?aq ?cup)
                                                      (was-empty ?aq) (not (empty ?aq))))
                           (exists (?aq - place ?ai - item)
                             (and (no-motion ?h ?cup) (approach ?aq ?cup) (was-at ?ai ?aq)
                                  (not (at ?ai ?aq))))))
    :effect (and (at ?g ?cup) (not (empty ?cup)) (set ?cup) (free ?h) (not (holding ?h ?g))
                 (increase (total-cost) 3)))
  (:action wash
    :parameters (?d - dish ?p - place)
    :precondition (and (base-at dishwasher) (at ?d ?p) (dishwasher-top ?p) (not (clean ?d)))
    :effect (and (clean ?d) (increase (total-cost) 30)))
  (:action cook
    :parameters (?c - cabbage ?p - place)
    :precondition (and (base-at working-table) (at ?c ?p) (microwave-top ?p) (clean ?c)
                       (not (cooked ?c)) (not (cooking ?c)))
    :effect (and (cooking ?c) (increase (total-cost) 1)))
  (:action wait-cooked
    :parameters (?c - cabbage)
    :precondition (and (cooking ?c))
    :effect (and (cooked ?c) (not (cooking ?c)) (increase (total-cost) 60))))
