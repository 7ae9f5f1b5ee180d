# The clutter-retrieval AND/OR graph G_i of the paper's sections 5.1 and 6.1.1 (Fig. "combined",
# right): a dual-arm robot retrieves a target from a cluttered table with side grasps only.
# All hyper-arcs are OR alternatives from INIT#i; the TMP interface marks the ones whose actions
# the knowledge base cannot ground infeasible, which moves the choice to the next cheapest (a
# motion failure instead grows a new graph):
#   INIT -> grasped_target_object -> END                                   (success)
#   INIT -> pushed_largest_object                                          (failure: next graph)
#   INIT -> grasped_object_closest_target_object -> placed_object_storage_area (failure)
#   INIT -> grasped_object_closest_to_arms       -> placed_object_storage_area (failure)
# `arm` is grounded at run time to the arm closest to the object (paper 6.1.1). The storage area
# is by the right arm: an object held by the left arm is handed over first.
graph: clutter
root: INIT
nodes:
  - name: grasped_target_object
  - name: END
    terminal: success
  - name: pushed_largest_object
    terminal: failure
    cost: 10             # expected cost of the further graph a re-arrangement needs
  - name: grasped_object_closest_target_object
  - name: grasped_object_closest_to_arms
  - name: placed_object_storage_area
    terminal: failure
    cost: 10
augmented_arcs:
  - name: grasp_target
    parent: grasped_target_object
    cost: 1
    actions:
      - {name: grasp, role: arm, args: [target]}
  - name: push_largest_object
    parent: pushed_largest_object
    cost: 2
    actions:
      - {name: push, role: arm, args: [largest_blocking_object]}
  - name: grasp_object_closest_to_target
    parent: grasped_object_closest_target_object
    cost: 2
    actions:
      - {name: grasp, role: arm, args: [blocking_object_closest_to_target]}
  - name: grasp_object_closest_to_arms
    parent: grasped_object_closest_to_arms
    cost: 3
    actions:
      - {name: grasp, role: arm, args: [blocking_object_closest_to_arms]}
hyperarcs:
  - name: lift_target
    children: [grasped_target_object]
    parent: END
    cost: 0
    actions:
      - {name: lift, role: arm, args: [target]}
  - name: store_from_right_arm_a
    children: [grasped_object_closest_target_object]
    parent: placed_object_storage_area
    cost: 1
    actions:
      - {name: place, role: right_arm, args: [held_object, storage_area]}
  - name: store_by_handover_a
    children: [grasped_object_closest_target_object]
    parent: placed_object_storage_area
    cost: 3
    actions:
      - {name: hand_over, role: left_arm, args: [held_object]}
      - {name: take_over, role: right_arm, args: [held_object]}
      - {name: place, role: right_arm, args: [held_object, storage_area]}
  - name: store_from_right_arm_b
    children: [grasped_object_closest_to_arms]
    parent: placed_object_storage_area
    cost: 1
    actions:
      - {name: place, role: right_arm, args: [held_object, storage_area]}
  - name: store_by_handover_b
    children: [grasped_object_closest_to_arms]
    parent: placed_object_storage_area
    cost: 3
    actions:
      - {name: hand_over, role: left_arm, args: [held_object]}
      - {name: take_over, role: right_arm, args: [held_object]}
      - {name: place, role: right_arm, args: [held_object, storage_area]}
