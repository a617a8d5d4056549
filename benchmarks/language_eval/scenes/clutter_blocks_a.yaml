# Fifteen blocks in four colours in three loose rows, as in a crowdsourced pick-one-block study.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: clutter_blocks_a
description: "Fifteen blocks in four colours in three loose rows, as in a crowdsourced pick-one-block study."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.5, 1, 0.72], pose: {xyz: [0.8, 0, 0.36]}}
  - {name: b01, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, 0.35, 0.745]}}
  - {name: b02, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.64, 0.18, 0.745]}}
  - {name: b03, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.61, 0.02, 0.745]}}
  - {name: b04, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.63, -0.16, 0.745]}}
  - {name: b05, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, -0.34, 0.745]}}
  - {name: b06, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.76, 0.15, 0.745]}}
  - {name: b07, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.76, 0.1, 0.745]}}
  - {name: b08, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.73, -0.06, 0.745]}}
  - {name: b09, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.77, -0.25, 0.745]}}
  - {name: b10, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.75, -0.42, 0.745]}}
  - {name: b11, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, 0.38, 0.745]}}
  - {name: b12, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.9, 0.22, 0.745]}}
  - {name: b13, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.87, 0.02, 0.745]}}
  - {name: b14, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.91, -0.14, 0.745]}}
  - {name: b15, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.89, -0.31, 0.745]}}
language: []
expect: {}
