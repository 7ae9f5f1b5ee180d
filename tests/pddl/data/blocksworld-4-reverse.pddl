; A tower a-b-c-d (a on top) to be reversed: unstack 3, then 3 pick-up/stack pairs... optimal 8.
(define (problem blocks-4-reverse)
  (:domain blocks)
  (:objects a b c d)
  (:init (clear a) (on a b) (on b c) (on c d) (ontable d) (handempty))
  (:goal (and (on d c) (on c b) (on b a))))
