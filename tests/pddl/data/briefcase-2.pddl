; Two items go to different places: paper to the office, keys to the car; the briefcase ends
; home. put-in paper, put-in keys, move office, take-out paper, move car, take-out keys,
; move home = 7.
(define (problem briefcase-2)
  (:domain briefcase)
  (:objects home office car - location paper keys - portable)
  (:init (at-b home) (at paper home) (at keys home))
  (:goal (and (at paper office) (at keys car) (at-b home) (not (in paper)) (not (in keys)))))
