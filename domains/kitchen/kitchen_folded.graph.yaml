# The folded kitchen AND/OR graph the paper's section 6.1.3 describes beside its unfolded single
# step (kitchen.graph.yaml): one serving per graph as there, but
# - the cabbage's sequence (pick, wash, cook, serve) and the glass's (fetch, wash) both start at
#   serving_started and meet only where the glass is put next to the served cabbage, so the graph
#   admits them in any order. The search takes the first feasible arc in arc order: the glass is
#   washed while the cabbage cooks, and fetched first where the cabbage is blocked by a radish;
# - the radish sub-sequence (pick one radish, put it down) appears once, as move_radish: the
#   knowledge base grounds it to "aside" while the radish blocks the serving's cabbage and to
#   "back to its initial pose" once the cabbage has left its own. It ends the graph in
#   radish_step_done, a failure node, so the network repeats the graph (the same serving goes on)
#   for each time a radish moves (the YAML spec has no lower graphs).
# The radish branch costs more than any serving (its failure node's cost 60 against at most
# 28 + 20), so the search takes it only when the serving's branch has no way left: its cabbage
# is blocked (pick_cabbage without motion) or a radish stands aside for it (no_radish_aside).
# Agent roles and grounding as in kitchen.graph.yaml (kitchen_idan_interface.h).
graph: kitchen_folded
root: INIT
nodes:
  - name: serving_started
  - name: radish_moved
  - name: radish_step_done
    terminal: failure
    cost: 60             # the next graph of the same serving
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
  - name: start_serving      # the knowledge base takes the serving up (or the next one)
    parent: serving_started
    cost: 0
hyperarcs:
  - name: pick_cabbage
    children: [serving_started]
    parent: cabbage_picked
    cost: 1
    actions:
      - {name: navigate, role: base, args: [working_table]}
      - {name: pick, role: arm, args: [cabbage]}
  - name: stage_cabbage
    children: [cabbage_picked]
    parent: cabbage_staged
    cost: 1
    actions:
      - {name: place, role: arm, args: [cabbage, staging_region]}
  - name: no_radish_aside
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
    children: [serving_started]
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
    children: [cabbage_cooked]
    parent: cabbage_served
    cost: 5
    actions:
      - {name: navigate, role: base, args: [working_table]}
      - {name: pick, role: arm, args: [cabbage]}
      - {name: navigate, role: base, args: [meal_table]}
      - {name: place, role: arm, args: [cabbage, meal_table]}
  - name: serve_glass
    children: [cabbage_served, glass_clean]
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
  - name: move_radish
    children: [serving_started]
    parent: radish_moved
    cost: 2
    actions:
      - {name: navigate, role: base, args: [working_table]}
      - {name: pick, role: arm, args: [radish]}
      - {name: place, role: arm, args: [radish, aside_region_or_initial_pose]}
  - name: continue_serving
    children: [radish_moved]
    parent: radish_step_done
    cost: 0
