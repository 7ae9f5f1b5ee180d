; Two packages crossing between two cities in opposite directions.
(define (problem logistics-2)
  (:domain logistics)
  (:objects c1 c2 - city apt1 apt2 - airport po1 po2 - location t1 t2 - truck plane - airplane
            p1 p2 - package)
  (:init (in-city apt1 c1) (in-city po1 c1) (in-city apt2 c2) (in-city po2 c2)
         (at t1 po1) (at t2 po2) (at plane apt1) (at p1 po1) (at p2 po2))
  (:goal (and (at p1 po2) (at p2 po1))))
