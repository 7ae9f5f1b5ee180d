; Tower of Hanoi, the IPC-1998 STRIPS encoding (one abstract move per step, no arms): the
; reference encoding. `(smaller ?x ?y)`: ?y is smaller than ?x (pegs are larger than every disc).
(define (domain hanoi)
  (:requirements :strips)
  (:predicates (clear ?x) (on ?x ?y) (smaller ?x ?y))
  (:action move
    :parameters (?disc ?from ?to)
    :precondition (and (smaller ?to ?disc) (on ?disc ?from) (clear ?disc) (clear ?to))
    :effect (and (clear ?from) (on ?disc ?to) (not (on ?disc ?from)) (not (clear ?to)))))
