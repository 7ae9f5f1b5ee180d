# The Tower of Hanoi AND/OR graph G_i of the paper's section 6.1.2 (Fig. "hanoi_graph"): one
# graph moves one disk. After the scene is acquired (updated), one move i -> j is selected
# (checked_ij), the disk is picked from rod i (picked_i) and placed on rod j directly by the same
# arm (placed_to_rod_j) or, when rod j is out of that arm's reach, after a handover between the
# arms (handed_over_left | handed_over_right, then handed_over). A check of the configuration
# (staged) ends the graph in all_done (success) or not_done (failure: the next graph moves the
# next disk). A disk left in a hand by a failed place or hand-over is moved on from there (the
# move from its rod is selected, its pick does nothing) or put back on the rod it came from
# (put_back_on_i: the way out when no move of it has a motion; handed back first when the arm
# holding it does not reach that rod). All hyper-arcs are OR alternatives; the knowledge base marks illegal moves and
# unreachable placements infeasible. Hyper-arcs without actions are symbolic steps: no agent,
# no motion, decided by the knowledge base.
#
# Size: 20 nodes (with INIT) and 38 hyper-arcs; the paper reports 21 nodes and 33 hyper-arcs for
# its figure, which is not reproduced in the text. The differences: the handover here can go
# either way (to the left or to the right arm, 2 x 3 arcs from picked_i, joined in
# handed_over), where the paper's sequence names handed_over_left, handed_over_right and
# handed_over in a row; and the 3 put_back_on_i arcs, which the paper does not mention. Every
# state the paper's text names is here.
graph: hanoi
root: INIT
nodes:
  - name: updated
  - name: checked_12
  - name: checked_13
  - name: checked_21
  - name: checked_23
  - name: checked_31
  - name: checked_32
  - name: picked_1
  - name: picked_2
  - name: picked_3
  - name: handed_over_left
  - name: handed_over_right
  - name: handed_over
  - name: placed_to_rod_1
  - name: placed_to_rod_2
  - name: placed_to_rod_3
  - name: staged
  - name: all_done
    terminal: success
  - name: not_done
    terminal: failure
    cost: 10             # expected cost of the further graphs
augmented_arcs:
  - name: update_scene
    parent: updated
    cost: 0
    actions:
      - {name: perceive, role: camera, args: [rods, disks]}
hyperarcs:
  - name: select_move_12
    children: [updated]
    parent: checked_12
    cost: 0
  - name: select_move_13
    children: [updated]
    parent: checked_13
    cost: 0
  - name: select_move_21
    children: [updated]
    parent: checked_21
    cost: 0
  - name: select_move_23
    children: [updated]
    parent: checked_23
    cost: 0
  - name: select_move_31
    children: [updated]
    parent: checked_31
    cost: 0
  - name: select_move_32
    children: [updated]
    parent: checked_32
    cost: 0
  - name: put_back_on_1
    children: [updated]
    parent: placed_to_rod_1
    cost: 4              # no cheaper than a move on of the held disk (2; 4 with a hand-over)
    actions:
      - {name: place, role: arm, args: [held_disk, rod_1]}
  - name: put_back_on_2
    children: [updated]
    parent: placed_to_rod_2
    cost: 4
    actions:
      - {name: place, role: arm, args: [held_disk, rod_2]}
  - name: put_back_on_3
    children: [updated]
    parent: placed_to_rod_3
    cost: 4
    actions:
      - {name: place, role: arm, args: [held_disk, rod_3]}
  - name: pick_from_1_for_2
    children: [checked_12]
    parent: picked_1
    cost: 1
    actions:
      - {name: pick, role: arm, args: [top_disk_of_rod_1]}
  - name: pick_from_1_for_3
    children: [checked_13]
    parent: picked_1
    cost: 1
    actions:
      - {name: pick, role: arm, args: [top_disk_of_rod_1]}
  - name: pick_from_2_for_1
    children: [checked_21]
    parent: picked_2
    cost: 1
    actions:
      - {name: pick, role: arm, args: [top_disk_of_rod_2]}
  - name: pick_from_2_for_3
    children: [checked_23]
    parent: picked_2
    cost: 1
    actions:
      - {name: pick, role: arm, args: [top_disk_of_rod_2]}
  - name: pick_from_3_for_1
    children: [checked_31]
    parent: picked_3
    cost: 1
    actions:
      - {name: pick, role: arm, args: [top_disk_of_rod_3]}
  - name: pick_from_3_for_2
    children: [checked_32]
    parent: picked_3
    cost: 1
    actions:
      - {name: pick, role: arm, args: [top_disk_of_rod_3]}
  - name: place_1_on_2
    children: [picked_1]
    parent: placed_to_rod_2
    cost: 1
    actions:
      - {name: place, role: arm, args: [held_disk, rod_2]}
  - name: place_1_on_3
    children: [picked_1]
    parent: placed_to_rod_3
    cost: 1
    actions:
      - {name: place, role: arm, args: [held_disk, rod_3]}
  - name: place_2_on_1
    children: [picked_2]
    parent: placed_to_rod_1
    cost: 1
    actions:
      - {name: place, role: arm, args: [held_disk, rod_1]}
  - name: place_2_on_3
    children: [picked_2]
    parent: placed_to_rod_3
    cost: 1
    actions:
      - {name: place, role: arm, args: [held_disk, rod_3]}
  - name: place_3_on_1
    children: [picked_3]
    parent: placed_to_rod_1
    cost: 1
    actions:
      - {name: place, role: arm, args: [held_disk, rod_1]}
  - name: place_3_on_2
    children: [picked_3]
    parent: placed_to_rod_2
    cost: 1
    actions:
      - {name: place, role: arm, args: [held_disk, rod_2]}
  - name: hand_to_left_from_1
    children: [picked_1]
    parent: handed_over_left
    cost: 2
    actions:
      - {name: hand_over, role: right_arm, args: [held_disk]}
      - {name: take_over, role: left_arm, args: [held_disk]}
  - name: hand_to_left_from_2
    children: [picked_2]
    parent: handed_over_left
    cost: 2
    actions:
      - {name: hand_over, role: right_arm, args: [held_disk]}
      - {name: take_over, role: left_arm, args: [held_disk]}
  - name: hand_to_left_from_3
    children: [picked_3]
    parent: handed_over_left
    cost: 2
    actions:
      - {name: hand_over, role: right_arm, args: [held_disk]}
      - {name: take_over, role: left_arm, args: [held_disk]}
  - name: hand_to_right_from_1
    children: [picked_1]
    parent: handed_over_right
    cost: 2
    actions:
      - {name: hand_over, role: left_arm, args: [held_disk]}
      - {name: take_over, role: right_arm, args: [held_disk]}
  - name: hand_to_right_from_2
    children: [picked_2]
    parent: handed_over_right
    cost: 2
    actions:
      - {name: hand_over, role: left_arm, args: [held_disk]}
      - {name: take_over, role: right_arm, args: [held_disk]}
  - name: hand_to_right_from_3
    children: [picked_3]
    parent: handed_over_right
    cost: 2
    actions:
      - {name: hand_over, role: left_arm, args: [held_disk]}
      - {name: take_over, role: right_arm, args: [held_disk]}
  - name: release_to_left
    children: [handed_over_left]
    parent: handed_over
    cost: 0
    actions:
      - {name: retract, role: right_arm}
  - name: release_to_right
    children: [handed_over_right]
    parent: handed_over
    cost: 0
    actions:
      - {name: retract, role: left_arm}
  - name: place_after_handover_on_1
    children: [handed_over]
    parent: placed_to_rod_1
    cost: 1
    actions:
      - {name: place, role: arm, args: [held_disk, rod_1]}
  - name: place_after_handover_on_2
    children: [handed_over]
    parent: placed_to_rod_2
    cost: 1
    actions:
      - {name: place, role: arm, args: [held_disk, rod_2]}
  - name: place_after_handover_on_3
    children: [handed_over]
    parent: placed_to_rod_3
    cost: 1
    actions:
      - {name: place, role: arm, args: [held_disk, rod_3]}
  - name: check_after_1
    children: [placed_to_rod_1]
    parent: staged
    cost: 0
  - name: check_after_2
    children: [placed_to_rod_2]
    parent: staged
    cost: 0
  - name: check_after_3
    children: [placed_to_rod_3]
    parent: staged
    cost: 0
  - name: all_disks_on_goal_rod
    children: [staged]
    parent: all_done
    cost: 0
  - name: disks_left_to_move
    children: [staged]
    parent: not_done
    cost: 0
