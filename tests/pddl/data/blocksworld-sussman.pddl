; The Sussman anomaly: C on A; goal A on B on C. Optimal: 6 steps.
(define (problem sussman)
  (:domain blocks)
  (:objects a b c)
  (:init (clear c) (on c a) (ontable a) (clear b) (ontable b) (handempty))
  (:goal (and (on a b) (on b c))))
