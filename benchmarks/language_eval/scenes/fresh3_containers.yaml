# Containers and supports of different sizes: an open box, a small and a large bowl, two stacked books with a mug on top, a plate, and a small and a large yellow block.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: fresh3_containers
description: "An open box, two bowls of different sizes, a stack of two books with a mug on it, a plate and two yellow blocks."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: c01, category: box, color: brown, size: [0.2, 0.2, 0.12], shape: container, pose: {xyz: [0.85, -0.3, 0.78]}}
  - {name: c02, category: bowl, color: blue, size: [0.12, 0.12, 0.06], pose: {xyz: [0.63, -0.3, 0.75]}}
  - {name: c03, category: bowl, color: blue, size: [0.2, 0.2, 0.07], pose: {xyz: [0.95, 0.05, 0.755]}}
  - {name: c04, category: book, color: red, size: [0.15, 0.22, 0.03], pose: {xyz: [0.7, 0.3, 0.735]}}
  - {name: c05, category: book, color: green, size: [0.15, 0.22, 0.03], pose: {xyz: [0.7, 0.3, 0.765]}}
  - {name: c06, category: mug, color: white, size: [0.08, 0.08, 0.1], pose: {xyz: [0.7, 0.3, 0.83]}}
  - {name: c07, category: block, color: yellow, size: [0.04, 0.04, 0.04], pose: {xyz: [0.65, 0.05, 0.74]}}
  - {name: c08, category: block, color: yellow, size: [0.07, 0.07, 0.07], pose: {xyz: [0.8, 0.12, 0.755]}}
  - {name: c09, category: plate, color: white, size: [0.22, 0.22, 0.02], pose: {xyz: [1.02, 0.36, 0.73]}}
language: []
expect: {}
