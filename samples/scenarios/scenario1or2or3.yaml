# Any one of scenarios 1, 2 and 3.
name: scenario1or2or3
description: "Any one of scenarios 1, 2 and 3."
world: ../worlds/office.yaml
spec: ../specs/scenario1or2or3.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
