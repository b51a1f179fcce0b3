# Scenarios 2 and 3 as one standard LTL_f formula.
name: flat23
description: "Scenarios 2 and 3 as one standard LTL_f formula."
world: ../worlds/office.yaml
spec: ../specs/flat23.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
