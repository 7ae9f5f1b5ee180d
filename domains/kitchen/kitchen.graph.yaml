# The kitchen AND/OR graph of the paper's section 6.1.3 (Fig. "kitchen_graph"): a PR2-like robot
# with a mobile base prepares one serving per graph: it moves a blocking radish aside, picks a
# cabbage, puts the radish back (non-monotonic: the radish is moved twice), washes the cabbage in
# the dishwasher, cooks it in the microwave, cleans a glass while the cabbage cooks, and sets
# cabbage and glass on the meal table. A check ends the graph in table_set (success: every diner
# served) or one_more_serving (failure: the next graph prepares the next serving).
# The paper's figure is an unfolded single step; this graph keeps its states and adds the OR
# choice of whether a radish blocks (cabbage_reachable has two arcs) and two AND arcs that say
# what must hold together (radish back only after the cabbage is staged; serve the cabbage only
# with a clean glass ready).
# Agent roles: base (navigation), arm (left or right, grounded at run time by geometry), robot
# (non-geometric actions: cook, clean, wait change only the symbolic state). Hyper-arcs without
# actions are symbolic steps decided by the knowledge base. The TMP interface
# (domains/kitchen/include/tamp/domains/kitchen/kitchen_idan_interface.h) grounds every arc by
# name; a navigation to where the base already is is left out.
graph: kitchen
root: INIT
nodes:
  - name: at_working_table
  - name: radish_aside
  - name: cabbage_reachable
  - name: cabbage_picked
  - name: cabbage_staged
  - name: radish_restored
  - name: cabbage_in_dishwasher
  - name: cabbage_washed
  - name: cabbage_in_microwave
  - name: cabbage_cooking
  - name: cabbage_cooked
  - name: glass_in_dishwasher
  - name: glass_clean
  - name: cabbage_served
  - name: glass_served
  - name: table_set
    terminal: success
  - name: one_more_serving
    terminal: failure
    cost: 20             # expected cost of preparing a further serving
augmented_arcs:
  - name: go_to_working_table
    parent: at_working_table
    cost: 2
    actions:
      - {name: navigate, role: base, args: [working_table]}
hyperarcs:
  - name: move_radish_aside
    children: [at_working_table]
    parent: radish_aside
    cost: 2
    actions:
      - {name: pick, role: arm, args: [blocking_radish]}
      - {name: place, role: arm, args: [blocking_radish, aside_region]}
  - name: nothing_blocks
    children: [at_working_table]
    parent: cabbage_reachable
    cost: 0
  - name: radish_moved
    children: [radish_aside]
    parent: cabbage_reachable
    cost: 0
  - name: pick_cabbage
    children: [cabbage_reachable]
    parent: cabbage_picked
    cost: 1
    actions:
      - {name: pick, role: arm, args: [cabbage]}
  - name: stage_cabbage
    children: [cabbage_picked]
    parent: cabbage_staged
    cost: 1
    actions:
      - {name: place, role: arm, args: [cabbage, staging_region]}
  - name: put_radish_back
    children: [cabbage_staged, radish_aside]
    parent: radish_restored
    cost: 2
    actions:
      - {name: pick, role: arm, args: [blocking_radish]}
      - {name: place, role: arm, args: [blocking_radish, initial_pose]}
  - name: no_radish_to_restore
    children: [cabbage_staged]
    parent: radish_restored
    cost: 0
  - name: load_cabbage_in_dishwasher
    children: [radish_restored]
    parent: cabbage_in_dishwasher
    cost: 4
    actions:
      - {name: pick, role: arm, args: [cabbage]}
      - {name: navigate, role: base, args: [dishwasher]}
      - {name: place, role: arm, args: [cabbage, dishwasher]}
  - name: wash_cabbage
    children: [cabbage_in_dishwasher]
    parent: cabbage_washed
    cost: 1
    actions:
      - {name: wait, role: base, args: [dishwasher]}
  - name: load_cabbage_in_microwave
    children: [cabbage_washed]
    parent: cabbage_in_microwave
    cost: 4
    actions:
      - {name: pick, role: arm, args: [cabbage]}
      - {name: navigate, role: base, args: [working_table]}
      - {name: place, role: arm, args: [cabbage, microwave]}
  - name: cook_cabbage
    children: [cabbage_in_microwave]
    parent: cabbage_cooking
    cost: 1
    actions:
      - {name: cook, role: robot, args: [cabbage, microwave]}
  - name: load_glass_in_dishwasher
    children: [cabbage_cooking]
    parent: glass_in_dishwasher
    cost: 5
    actions:
      - {name: navigate, role: base, args: [meal_table]}
      - {name: pick, role: arm, args: [glass]}
      - {name: navigate, role: base, args: [dishwasher]}
      - {name: place, role: arm, args: [glass, dishwasher]}
  - name: clean_glass
    children: [glass_in_dishwasher]
    parent: glass_clean
    cost: 1
    actions:
      - {name: clean, role: robot, args: [glass, dishwasher]}
  - name: finish_cooking
    children: [cabbage_cooking]
    parent: cabbage_cooked
    cost: 0
    actions:
      - {name: wait, role: robot, args: [microwave]}
  - name: serve_cabbage
    children: [cabbage_cooked, glass_clean]
    parent: cabbage_served
    cost: 5
    actions:
      - {name: navigate, role: base, args: [working_table]}
      - {name: pick, role: arm, args: [cabbage]}
      - {name: navigate, role: base, args: [meal_table]}
      - {name: place, role: arm, args: [cabbage, meal_table]}
  - name: serve_glass
    children: [cabbage_served]
    parent: glass_served
    cost: 5
    actions:
      - {name: navigate, role: base, args: [dishwasher]}
      - {name: pick, role: arm, args: [glass]}
      - {name: navigate, role: base, args: [meal_table]}
      - {name: place, role: arm, args: [glass, next_to_cabbage]}
  - name: both_servings_ready
    children: [glass_served]
    parent: table_set
    cost: 0
  - name: another_serving_needed
    children: [glass_served]
    parent: one_more_serving
    cost: 0
