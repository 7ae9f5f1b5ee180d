# The AND/OR graph G_i of one robot in multi-robot clutter (paper sections 5.2.4 and 6.2): each
# robot has its own network of these graphs and works on one allotted task (target) at a time,
# retrieving it from the cluttered table with side grasps only. All hyper-arcs are OR
# alternatives from INIT#i; the motion level marks the ones it cannot realise infeasible, which
# moves the choice to the next cheapest:
#   INIT -> grasped_target_object -> END                                   (success)
#   INIT -> grasped_object_closest_to_robot -> placed_object_safe_space    (failure: next graph)
# `robot` is the robot whose network this is; `target` its current task's target;
# `blocking_object_closest_to_robot` the object closest to the robot, among those that must leave
# before it can grasp the target, that it can grasp now. Re-arranged objects go to the robot's
# safe space outside the workspace.
graph: multi_clutter
root: INIT
nodes:
  - name: grasped_target_object
  - name: END
    terminal: success
  - name: grasped_object_closest_to_robot
  - name: placed_object_safe_space
    terminal: failure
    cost: 10             # expected cost of the further graph a re-arrangement needs
augmented_arcs:
  - name: grasp_target
    parent: grasped_target_object
    cost: 1
    actions:
      - {name: grasp, role: robot, args: [target]}
  - name: grasp_object_closest_to_robot
    parent: grasped_object_closest_to_robot
    cost: 2
    actions:
      - {name: grasp, role: robot, args: [blocking_object_closest_to_robot]}
hyperarcs:
  - name: retrieve_target
    children: [grasped_target_object]
    parent: END
    cost: 0
    actions:
      - {name: lift, role: robot, args: [target]}
  - name: store_in_safe_space
    children: [grasped_object_closest_to_robot]
    parent: placed_object_safe_space
    cost: 1
    actions:
      - {name: place, role: robot, args: [held_object, safe_space]}
