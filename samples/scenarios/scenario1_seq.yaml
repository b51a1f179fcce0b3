# Scenario 1': scenario 1 with its two tasks in sequence.
name: scenario1_seq
description: "Scenario 1': scenario 1 with its two tasks in sequence."
world: ../worlds/office.yaml
spec: ../specs/scenario1_seq.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
