; Bring the paper and the dictionary from home to the office and leave the dictionary there,
; the paper must end outside the briefcase too. Optimal: put-in x2, move, take-out x2 = 5.
(define (problem briefcase-1)
  (:domain briefcase)
  (:objects home office - location paper dictionary - portable)
  (:init (at-b home) (at paper home) (at dictionary home))
  (:goal (and (at paper office) (at dictionary office) (not (in paper)) (not (in dictionary)))))
