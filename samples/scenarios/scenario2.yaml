# Scenario 2: documents from the printer to desks d10, d7 and d5, avoiding public areas.
name: scenario2
description: "Scenario 2: documents from the printer to desks d10, d7 and d5, avoiding public areas."
world: ../worlds/office.yaml
spec: ../specs/scenario2.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
