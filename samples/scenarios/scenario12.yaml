# Scenarios 1 and 2 together.
name: scenario12
description: "Scenarios 1 and 2 together."
world: ../worlds/office.yaml
spec: ../specs/scenario12.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
