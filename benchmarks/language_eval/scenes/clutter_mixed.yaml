# Cups, cans, bowls and blocks in red, white and blue.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: clutter_mixed
description: "Cups, cans, bowls and blocks in red, white and blue."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: m01, category: cup, color: red, size: [0.07, 0.07, 0.09], pose: {xyz: [0.64, 0.3, 0.765]}}
  - {name: m02, category: cup, color: white, size: [0.07, 0.07, 0.09], pose: {xyz: [0.66, 0.1, 0.765]}}
  - {name: m03, category: cup, color: blue, size: [0.07, 0.07, 0.09], pose: {xyz: [0.64, -0.12, 0.765]}}
  - {name: m04, category: can, color: red, size: [0.066, 0.066, 0.12], pose: {xyz: [0.78, 0.34, 0.78]}}
  - {name: m05, category: can, color: blue, size: [0.066, 0.066, 0.12], pose: {xyz: [0.8, 0.14, 0.78]}}
  - {name: m06, category: can, color: white, size: [0.066, 0.066, 0.12], pose: {xyz: [0.79, -0.32, 0.78]}}
  - {name: m07, category: bowl, color: red, size: [0.15, 0.15, 0.06], pose: {xyz: [0.86, -0.1, 0.75]}}
  - {name: m08, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, -0.32, 0.745]}}
  - {name: m09, category: block, color: white, size: [0.05, 0.05, 0.05], pose: {xyz: [0.72, 0.44, 0.745]}}
  - {name: m10, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.74, -0.03, 0.745]}}
  - {name: m11, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, 0.42, 0.745]}}
  - {name: m12, category: plate, color: white, size: [0.2, 0.2, 0.02], pose: {xyz: [0.98, 0.2, 0.73]}}
  - {name: m13, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, -0.45, 0.745]}}
  - {name: m14, category: block, color: white, size: [0.05, 0.05, 0.05], pose: {xyz: [0.9, -0.4, 0.745]}}
language: []
expect: {}
