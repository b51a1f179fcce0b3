# Scenarios 2 and 3 together.
name: scenario23
description: "Scenarios 2 and 3 together."
world: ../worlds/office.yaml
spec: ../specs/scenario23.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
