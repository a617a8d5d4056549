# Seven green and blue blocks in a diagonal line from the speaker's left near corner to the robot's left far side; two cups, a bowl and one more blue block off the line.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: fresh3_diagonal
description: "A diagonal line of seven green and blue blocks, with two cups, a bowl and a blue block off the line."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: d01, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [1.0, -0.4, 0.745]}}
  - {name: d02, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.93, -0.27, 0.745]}}
  - {name: d03, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.87, -0.13, 0.745]}}
  - {name: d04, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, 0.0, 0.745]}}
  - {name: d05, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.73, 0.13, 0.745]}}
  - {name: d06, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.67, 0.27, 0.745]}}
  - {name: d07, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, 0.4, 0.745]}}
  - {name: d08, category: cup, color: white, size: [0.07, 0.07, 0.09], pose: {xyz: [0.65, -0.25, 0.765]}}
  - {name: d09, category: cup, color: red, size: [0.07, 0.07, 0.09], pose: {xyz: [0.98, 0.25, 0.765]}}
  - {name: d10, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.65, -0.14, 0.745]}}
  - {name: d11, category: bowl, color: gray, size: [0.15, 0.15, 0.06], pose: {xyz: [1.0, 0.05, 0.75]}}
language: []
expect: {}
