# A closed brown box in the middle with a red block on top and blocks on its four sides; red and green blocks further out and two yellow cups.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: fresh3_around_box
description: "Red and green blocks around and on a box in the middle of the table, with two yellow cups."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: b00, category: box, color: brown, size: [0.2, 0.2, 0.12], pose: {xyz: [0.8, 0.0, 0.78]}}
  - {name: b01, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, 0.0, 0.745]}}
  - {name: b02, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.65, 0.0, 0.745]}}
  - {name: b03, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, -0.16, 0.745]}}
  - {name: b04, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, 0.16, 0.745]}}
  - {name: b05, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, 0.0, 0.865]}}
  - {name: b06, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.95, 0.16, 0.745]}}
  - {name: b07, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, -0.3, 0.745]}}
  - {name: b08, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, 0.22, 0.745]}}
  - {name: b09, category: cup, color: yellow, size: [0.07, 0.07, 0.09], pose: {xyz: [1.0, -0.35, 0.765]}}
  - {name: b10, category: cup, color: yellow, size: [0.07, 0.07, 0.09], pose: {xyz: [0.9, 0.4, 0.765]}}
language: []
expect: {}
