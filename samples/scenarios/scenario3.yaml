# Scenario 3: photos in m1, m4, m6; a document from d5 to d3; guide a person from d11 to m6.
name: scenario3
description: "Scenario 3: photos in m1, m4, m6; a document from d5 to d3; guide a person from d11 to m6."
world: ../worlds/office.yaml
spec: ../specs/scenario3.hltl
robots:
  count: 6        # placed on unlabelled cells, drawn with the seed (as in the paper's trials)
  seed: 0
planner:
  heuristics: all
  objective: sum
