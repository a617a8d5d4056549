# Twelve blocks in three colours around a plate, a cup and a bowl; one block sits on the plate.
# Robot at the origin facing +x; the speaker stands across the table facing it (speaker's left = robot's right = -y).
name: clutter_landmarks
description: "Twelve blocks in three colours around a plate, a cup and a bowl; one block sits on the plate."
random_seed: 0
duration: 12.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.5, 1, 0.72], pose: {xyz: [0.8, 0, 0.36]}}
  - {name: plate, category: plate, color: white, size: [0.2, 0.2, 0.02], pose: {xyz: [0.8, 0.25, 0.73]}}
  - {name: cup, category: cup, color: white, size: [0.07, 0.07, 0.09], pose: {xyz: [0.7, -0.2, 0.765]}}
  - {name: bowl, category: bowl, color: gray, size: [0.15, 0.15, 0.06], pose: {xyz: [0.85, -0.25, 0.75]}}
  - {name: k01, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, 0.3, 0.745]}}
  - {name: k02, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.78, 0.05, 0.745]}}
  - {name: k03, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.63, -0.22, 0.745]}}
  - {name: k04, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.9, -0.05, 0.745]}}
  - {name: k05, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.62, 0.1, 0.745]}}
  - {name: k06, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.66, -0.02, 0.745]}}
  - {name: k07, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.8, 0.25, 0.765]}}
  - {name: k08, category: block, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.9, -0.4, 0.745]}}
  - {name: k09, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.64, -0.4, 0.745]}}
  - {name: k10, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.76, 0.42, 0.745]}}
  - {name: k11, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.93, 0.1, 0.745]}}
  - {name: k12, category: block, color: green, size: [0.05, 0.05, 0.05], pose: {xyz: [0.75, -0.42, 0.745]}}
language: []
expect: {}
