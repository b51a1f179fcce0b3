# Scenario 2': scenario 2 with its deliveries in sequence.
name: scenario2_seq
description: "Scenario 2': scenario 2 with its deliveries in sequence."
world: ../worlds/office.yaml
spec: ../specs/scenario2_seq.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
