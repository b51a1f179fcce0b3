# Scenario 2 as one standard LTL_f formula.
name: flat2
description: "Scenario 2 as one standard LTL_f formula."
world: ../worlds/office.yaml
spec: ../specs/flat2.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
