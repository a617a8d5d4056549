# Groups: a cluster of four greens and a lone green, a pair of yellows and a lone yellow, a blue surrounded by reds, a block on a book.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: clutter_groups
description: "Groups: a cluster of four greens and a lone green, a pair of yellows and a lone yellow, a blue surrounded by reds, a block on a book."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: g01, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.63, 0.28, 0.745]}}
  - {name: g02, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.68, 0.28, 0.745]}}
  - {name: g03, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.63, 0.33, 0.745]}}
  - {name: g04, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.68, 0.33, 0.745]}}
  - {name: g05, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.88, -0.32, 0.745]}}
  - {name: g06, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.85, 0.15, 0.745]}}
  - {name: g07, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.85, 0.2, 0.745]}}
  - {name: g08, category: block, color: yellow, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, -0.36, 0.745]}}
  - {name: g09, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.76, -0.1, 0.745]}}
  - {name: g10, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.76, -0.02, 0.745]}}
  - {name: g11, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.76, -0.18, 0.745]}}
  - {name: g12, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.68, -0.1, 0.745]}}
  - {name: g13, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.84, -0.1, 0.745]}}
  - {name: g14, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.64, 0.05, 0.745]}}
  - {name: g15, category: book, color: brown, size: [0.15, 0.22, 0.03], pose: {xyz: [0.86, 0.4, 0.735]}}
  - {name: g16, category: block, color: orange, size: [0.05, 0.05, 0.05], pose: {xyz: [0.86, 0.4, 0.775]}}
  - {name: g17, category: cup, color: orange, size: [0.07, 0.07, 0.09], pose: {xyz: [0.62, -0.18, 0.765]}}
  - {name: g18, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.92, 0.02, 0.745]}}
language: []
expect: {}
