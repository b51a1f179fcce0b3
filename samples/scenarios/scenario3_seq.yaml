# Scenario 3': scenario 3 with its tasks in sequence.
name: scenario3_seq
description: "Scenario 3': scenario 3 with its tasks in sequence."
world: ../worlds/office.yaml
spec: ../specs/scenario3_seq.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
