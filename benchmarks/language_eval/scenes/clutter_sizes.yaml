# Blocks and boxes of different sizes in blue, red and brown, two plates and a book.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: clutter_sizes
description: "Blocks and boxes of different sizes in blue, red and brown, two plates and a book."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: z01, category: block, color: blue, size: [0.03, 0.03, 0.03], pose: {xyz: [0.62, 0.3, 0.735]}}
  - {name: z02, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.64, 0.1, 0.745]}}
  - {name: z03, category: block, color: blue, size: [0.07, 0.07, 0.07], pose: {xyz: [0.66, -0.1, 0.755]}}
  - {name: z04, category: block, color: red, size: [0.04, 0.04, 0.04], pose: {xyz: [0.76, 0.34, 0.74]}}
  - {name: z05, category: block, color: red, size: [0.06, 0.06, 0.06], pose: {xyz: [0.76, -0.28, 0.75]}}
  - {name: z06, category: box, color: brown, size: [0.1, 0.1, 0.08], pose: {xyz: [0.85, 0.15, 0.76]}}
  - {name: z07, category: box, color: brown, size: [0.2, 0.2, 0.15], pose: {xyz: [0.96, -0.08, 0.795]}}
  - {name: z08, category: box, color: brown, size: [0.08, 0.08, 0.25], pose: {xyz: [0.86, 0.42, 0.845]}}
  - {name: z09, category: plate, color: white, size: [0.2, 0.2, 0.02], pose: {xyz: [0.68, -0.44, 0.73]}}
  - {name: z10, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.85, 0.15, 0.825]}}
  - {name: z11, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.76, 0.02, 0.745]}}
  - {name: z12, category: book, color: blue, size: [0.15, 0.22, 0.03], pose: {xyz: [0.92, -0.36, 0.735]}}
  - {name: z13, category: plate, color: white, size: [0.2, 0.2, 0.02], pose: {xyz: [1.02, 0.26, 0.73]}}
language: []
expect: {}
