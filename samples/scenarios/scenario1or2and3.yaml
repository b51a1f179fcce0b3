# Scenario 1 or 2, and scenario 3.
name: scenario1or2and3
description: "Scenario 1 or 2, and scenario 3."
world: ../worlds/office.yaml
spec: ../specs/scenario1or2and3.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
