# The single pick-and-place AND/OR graph G_pp of the paper's section 4 (Fig. "pick_place_graph"),
# augmented with current_configuration (n6). h1 is the AND arc: the object must be clear and the
# gripper empty before it can be in hand. Placing the target ends in success (target_on_table is
# the paper's success node); placing any other object aside ends in the failure node
# object_on_table, which grows the next graph of the network with the new configuration.
graph: pick_place
root: current_configuration
nodes:
  - name: object_clear
  - name: gripper_empty
  - name: object_in_hand
  - name: object_on_table
    terminal: failure
    cost: 5            # stands for the further graph a re-arrangement needs
  - name: target_on_table
    terminal: success
augmented_arcs:        # h4 (and the gripper check): the configuration grounds the start states
  - name: h4_perceive_object
    parent: object_clear
    cost: 0
    actions:
      - {name: perceive, role: camera, args: [selected_object]}
  - name: h4_check_gripper
    parent: gripper_empty
    cost: 0
    actions:
      - {name: check_gripper, role: arm}
hyperarcs:
  - name: h1_pick
    children: [object_clear, gripper_empty]
    parent: object_in_hand
    cost: 1
    actions:
      - {name: pick, role: arm, args: [selected_object]}
  - name: h2_place_target
    children: [object_in_hand]
    parent: target_on_table
    cost: 1
    actions:
      - {name: place, role: arm, args: [target, goal_region]}
  - name: h3_place_aside
    children: [object_in_hand]
    parent: object_on_table
    cost: 1
    actions:
      - {name: place, role: arm, args: [selected_object, free_region]}
