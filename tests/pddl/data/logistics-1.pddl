; One package from the post office of city 1 to that of city 2: truck, plane, truck = 9 steps.
(define (problem logistics-1)
  (:domain logistics)
  (:objects c1 c2 - city apt1 apt2 - airport po1 po2 - location t1 t2 - truck plane - airplane
            p1 - package)
  (:init (in-city apt1 c1) (in-city po1 c1) (in-city apt2 c2) (in-city po2 c2)
         (at t1 po1) (at t2 apt2) (at plane apt1) (at p1 po1))
  (:goal (at p1 po2)))
