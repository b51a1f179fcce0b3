# Scenario 1: empty the paper bin of desk d5 in the garbage room, bring back an empty bin.
name: scenario1
description: "Scenario 1: empty the paper bin of desk d5 in the garbage room, bring back an empty bin."
world: ../worlds/office.yaml
spec: ../specs/scenario1.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
