# The tucked-start twin of put_cube_slowly_near_person.yaml (issue 17: a user does not choose where the arm is).
# A person beside the table: an obstacle and a speed zone. The plate is near them, so the hand
# really moves inside the zone (a zone it never entered would be an untested check).
name: put_cube_slowly_near_person_from_tucked
random_seed: 0
duration: 20.0
robot:
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}
  torso_lift: 0.2
  # tucked (Fetch's tuck_arm pose): the planner unfolds the arm first
  initial_positions: {shoulder_pan_joint: 1.32, shoulder_lift_joint: 1.40, upperarm_roll_joint: -0.2,
                      elbow_flex_joint: 1.72, forearm_roll_joint: 0.0, wrist_flex_joint: 1.66,
                      wrist_roll_joint: 0.0}
  holding: cube
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}
  - {name: plate, category: plate, color: white, size: [0.22, 0.22, 0.02], pose: {xyz: [0.72, -0.42, 0.73]}}
  - {name: person, category: person, color: gray, size: [0.4, 0.4, 1.7], pose: {xyz: [0.75, -0.82, 0.85]}}
language:
  - {time: 0.0, text: "put the cube on the plate and move slowly when you get close to the person"}
expect:
  place: {object: cube, on: plate}
  speed_limit: {max_mps: 0.12, near: person, within_m: 0.4}
  collision_free: true
