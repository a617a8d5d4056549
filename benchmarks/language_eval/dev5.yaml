# dev5: a fifth fresh dev set for the human-style language evaluation (300 commands).
#
# Who: helper session "fresh5", started by the lead of the fifteenth session, 2026-12-17. Written by
# hand, blind, in one sitting, under the calibration set's rules.
#
# What the writer opened, and nothing else: benchmarks/language_eval/README.md and
# benchmarks/language_eval/check_items.py; the 12 original scene files benchmarks/language_eval/scenes/
# clutter_*.yaml and simple_*.yaml (read through a scratch script, simple_box.yaml also printed whole);
# the three scenarios scenarios/pick_second_green_from_your_right.yaml,
# scenarios/put_cube_dont_put_on_laptop.yaml and scenarios/put_cup_upright.yaml; dgg_drake/scenario.py
# and dgg_drake/vocabulary.py. (Directory listings of benchmarks/language_eval/, its scenes/ and
# scenarios/ showed file names only.) Not opened: anything under dgg_drake/grounding/, tests/, docs/,
# benchmarks/bench_grounding.py, any other item file (dev.yaml, dev2-4.yaml, test.yaml,
# calibration.yaml), the scenes/fresh_* and scenes/fresh3_* scenes, other helpers' worktrees or scratch
# directories, /work/scratch_lead, /work/shared/reference/fetch_kinematics.md. No item was grounded (no
# Grounder, no `dgg-drake ground`, no benchmark run) and the repository was not searched for phrasings.
#
# How: every command and expectation was written by hand, scene by scene, from a geometry listing made
# by a first scratch script (outside the repository): each object's position, size and volume, its 3-D
# distance to the speaker at (1.6, 0, 1.6) ("me") and to the robot base at the origin ("you"), the
# left-to-right order from the speaker's side (robot's order reversed) per colour and category, the order
# by x (table regions: "bottom"/"front" = the speaker's side, "top"/"back" = the robot's side), each
# object's nearest neighbours and edge gaps, what touches what and what rests on what. Near-ties found
# there were rewritten before the item was kept (e.g. the blue block farthest from the robot in
# clutter_blocks_a, 1.3 cm; the cup closest to the plate or to the middle blue block in clutter_mixed,
# 1.9 / 1.8 cm; the red block closest to the robot in clutter_sizes, 1.0 cm; any ordinal inside the red
# cross or corner-by-distance inside the green square of clutter_groups; the green block "closest to the
# plate" in clutter_landmarks, where centre distance and edge gap disagree), and two moves were changed
# so that the moved object would not land on another one.
# A second, separate scratch script then re-read this file and the scene files (plain YAML, none of
# the first script's code) and, for the 204 items with a machine-checkable spec (every item whose
# object or reference is picked out by an ordinal, superlative, relation, size, group, region, between
# or negative selection, every count behind an ordinal past the end, an ambiguity or a "one of", and the
# object held after a context line where it depends on geometry), recomputed the expected object or
# reference, checked the assumptions (counts for ordinals past the end, ambiguity, "one of"), and
# flagged margins under 2 cm (20 % in volume). First run: 0 mismatches, 1 near-tie flag (d5-065: the
# spec used the table-corner rule instead of the corner of the green square; with the right rule the
# margin is 5 cm and the expected object is unchanged); after that 0 mismatches, 0 near-ties. A run with
# two expectations deliberately changed caught every affected item. The remaining 96 items name their
# objects uniquely (one mug, "the red cup") or expect no object (stop, release, keep, unknown words);
# their perspective, direction (robot frame: "to my left" = right) and holding fields were linted by a
# third small script (lint.py). check_items.py's checks (scene_problems, is_cluttered, item_problems, unique ids)
# report 0 problems on this file.
#
# The mix: 300 items over all 15 original scenes, 200 on the six cluttered ones (clutter_blocks_a 34,
# clutter_groups 34, clutter_landmarks 33, clutter_mixed 33, clutter_rows 33, clutter_sizes 33), 66 on
# the six simple ones (11 each) and 34 on the three scenarios (12, 11, 11). Voices: plain 107, careless
# 42, precise 40, polite 40, terse 36, chatty 35. 32 items (10.7 %) should not be acted on: 21
# `understood: false` (8 colours and 6 objects not in the scene, 5 ordinals past the end, 2 nonsense)
# and 11 `ambiguous: true`; 4 more are "one of / any" items with `ambiguous: false`.
# 50 items have earlier lines in `context` (corrections, follow-ups), 69 start with an object held,
# 11 are tagged unattributed_perspective (the expectation is the speaker's-frame reading; 6 of them
# expect an object that depends on that reading: d5-026, d5-127, d5-142, d5-164, d5-185, d5-259).
# Longest text: 66 words.
items:
  - id: d5-001
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "red block closest to me"
    expect: {command: pick_up, object: b12}
  - id: d5-002
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [ordinal, perspective, robot]
    holding: null
    context: []
    text: "grab the 2nd blue from ur left"
    expect: {command: pick_up, object: b03}
  - id: d5-003
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [ordinal, region, perspective]
    holding: null
    context: []
    text: "Pick up the third block from my left in the row nearest to me."
    expect: {command: pick_up, object: b13}
  - id: d5-004
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [group, relation, filler]
    holding: null
    context: []
    text: "okay so, there's a green block stuck to a yellow one in the middle there, can you grab the green one?"
    expect: {command: pick_up, object: b06}
  - id: d5-005
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [relative_clause, relation, group, question]
    holding: null
    context: []
    text: "Could you please hand me the yellow block that's touching the green one?"
    expect: {command: pick_up, object: b07}
  - id: d5-006
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [superlative, robot, filler]
    holding: null
    context: []
    text: "right, so, the blue block nearest you, grab that one for me"
    expect: {command: pick_up, object: b03}
  - id: d5-007
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "Pick up the leftmost red block from my side."
    expect: {command: pick_up, object: b05}
  - id: d5-008
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [superlative, perspective, robot]
    holding: null
    context: []
    text: "rightmost green, your right"
    expect: {command: pick_up, object: b09}
  - id: d5-009
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [superlative, robot, typo]
    holding: null
    context: []
    text: "pick the yelow block closest to the robot"
    expect: {command: pick_up, object: b04}
  - id: d5-010
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [ordinal, region, perspective, robot]
    holding: null
    context: []
    text: "In the row closest to you, pick the second block from your left."
    expect: {command: pick_up, object: b02}
  - id: d5-011
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [relation, between, region]
    holding: null
    context: []
    text: "Pick up the green block between the yellow one and the red one at the front."
    expect: {command: pick_up, object: b13}
  - id: d5-012
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [superlative, region, perspective, question]
    holding: null
    context: []
    text: "Can you pass me the blue block on the far left, my left, in the middle row?"
    expect: {command: pick_up, object: b10}
  - id: d5-013
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [negative_selection, group, region]
    holding: null
    context: []
    text: "Pick up a yellow block, not the one at the front and not the one stuck to the green block."
    expect: {command: pick_up, object: b04}
  - id: d5-014
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [negative_selection, region]
    holding: null
    context: []
    text: "grab the red block thats not in the front or the back row"
    expect: {command: pick_up, object: b08}
  - id: d5-015
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [placement, distance, perspective, conversation]
    holding: b13
    context: ["Pick up the green block in the front row."]
    text: "Put it down about 10 centimetres to my left of the red block at the front."
    expect: {command: place, object: b13, reference: b12, relation: left_of, perspective: speaker, distance_m: 0.1}
  - id: d5-016
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [conversation, correction, superlative, perspective]
    holding: null
    context: ["Pick up the blue block on my far right."]
    text: "No, sorry, the one on my far left."
    expect: {command: pick_up, object: b10}
  - id: d5-017
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [conversation, placement, perspective, robot]
    holding: b14
    context: ["grab the yellow block closest to me"]
    text: "and put it on the right of the red block in the front row, your right"
    expect: {command: place, object: b14, reference: b12, relation: right_of, perspective: robot}
  - id: d5-018
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [move, distance, superlative, perspective]
    holding: null
    context: []
    text: "Move the blue block at my far left about 20 centimetres towards me."
    expect: {command: move, object: b10, direction: forward, distance_m: 0.2}
  - id: d5-019
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [speed, region, ordinal]
    holding: null
    context: []
    text: "Slowly pick up the green block in the middle of the front row."
    expect: {command: pick_up, object: b13, speed: slow}
  - id: d5-020
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [unknown_colour]
    holding: null
    context: []
    text: "Pick up the purple block."
    expect: {understood: false}
  - id: d5-021
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [ordinal_past_end, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the fifth yellow block from the left."
    expect: {understood: false}
  - id: d5-022
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [ambiguous]
    holding: null
    context: []
    text: "red block"
    expect: {ambiguous: true}
  - id: d5-023
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [superlative, relation, region, perspective]
    holding: null
    context: []
    text: "Pick up the block nearest to the blue one on my left in the front row."
    expect: {command: pick_up, object: b09}
  - id: d5-024
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [long, setup, region, perspective, superlative]
    holding: null
    context: []
    text: "So here's the thing, I'm building a little tower over on my side and I need pieces. There are three rows of blocks. In the row that's closest to me there are blue ones at both ends. Could you pick up the one at my right end, and don't knock the red one next to it."
    expect: {command: pick_up, object: b11}
  - id: d5-025
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [setup, ordinal, region, perspective]
    holding: null
    context: []
    text: "There are five blocks in the row closest to you. Take the fourth one counting from my left."
    expect: {command: pick_up, object: b02}
  - id: d5-026
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [map_words, region, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the block in the bottom right corner."
    expect: {command: pick_up, object: b11}
  - id: d5-027
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [superlative, speaker, question]
    holding: null
    context: []
    text: "Can you get the green block that's furthest from me?"
    expect: {command: pick_up, object: b02}
  - id: d5-028
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [stop, conversation]
    holding: null
    context: ["Pick up the yellow block in the middle row."]
    text: "stop! stop."
    expect: {command: stop}
  - id: d5-029
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [release, conversation]
    holding: b07
    context: ["Pick up the yellow block in the middle row."]
    text: "ok, let go of it"
    expect: {command: release}
  - id: d5-030
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [region, typo]
    holding: null
    context: []
    text: "pick up teh blue one in teh middle of the back row"
    expect: {command: pick_up, object: b03}
  - id: d5-031
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [superlative, ordinal, speaker]
    holding: null
    context: []
    text: "Pick up the red block that is second closest to me."
    expect: {command: pick_up, object: b08}
  - id: d5-032
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [negation, placement, correction, region]
    holding: b08
    context: ["Pick up the red block in the middle row."]
    text: "Put it next to the blue block at the back... no wait, don't put it there, put it next to the yellow block in the front row."
    expect: {command: place, object: b08, reference: b14, relation: next_to, negated: true}
  - id: d5-033
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [relative_clause, superlative, relation, region]
    holding: null
    context: []
    text: "Pick up the blue block that is closest to the yellow block at the back."
    expect: {command: pick_up, object: b03}
  - id: d5-034
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [superlative, relation]
    holding: null
    context: []
    text: "Would you mind picking up the yellow block nearest to the red block in the middle row?"
    expect: {command: pick_up, object: b04}
  - id: d5-035
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [group, lone]
    holding: null
    context: []
    text: "Pick up the green block that's by itself."
    expect: {command: pick_up, object: g05}
  - id: d5-036
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [group, lone]
    holding: null
    context: []
    text: "the lone yellow"
    expect: {command: pick_up, object: g08}
  - id: d5-037
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [group, surrounded, question]
    holding: null
    context: []
    text: "Could you pick up the blue block that's surrounded by red ones?"
    expect: {command: pick_up, object: g09}
  - id: d5-038
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [group, lone, negative_selection]
    holding: null
    context: []
    text: "grab the red block thats on its own, not the ones around the blue"
    expect: {command: pick_up, object: g18}
  - id: d5-039
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [relation, 'on']
    holding: null
    context: []
    text: "orange block on the book"
    expect: {command: pick_up, object: g16}
  - id: d5-040
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [negative_selection]
    holding: null
    context: []
    text: "Pick up the orange block, not the cup."
    expect: {command: pick_up, object: g16}
  - id: d5-041
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [group, one_of]
    holding: null
    context: []
    text: "Pick up one of the green blocks in the square, any of them."
    expect: {ambiguous: false, command: pick_up}
  - id: d5-042
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "green block closest 2 me"
    expect: {command: pick_up, object: g05}
  - id: d5-043
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [group, pair, perspective]
    holding: null
    context: []
    text: "Of the two yellow blocks sitting together, pick up the one on my left."
    expect: {command: pick_up, object: g06}
  - id: d5-044
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [group, pair, perspective, robot]
    holding: null
    context: []
    text: "of the 2 yellow ones touching, take the one on ur left"
    expect: {command: pick_up, object: g07}
  - id: d5-045
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [group, superlative, speaker]
    holding: null
    context: []
    text: "Out of the four red blocks around the blue one, pick up the one closest to me."
    expect: {command: pick_up, object: g13}
  - id: d5-046
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [group, between, surrounded]
    holding: null
    context: []
    text: "Pick up the block in the middle of the red ones."
    expect: {command: pick_up, object: g09}
  - id: d5-047
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [relative_clause, superlative, relation]
    holding: null
    context: []
    text: "Pick up the red block that is nearest to the orange cup."
    expect: {command: pick_up, object: g12}
  - id: d5-048
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [conversation, placement, 'on']
    holding: g16
    context: ["Pick up the orange block."]
    text: "Great, and now just put it back on the book, sorry about that."
    expect: {command: place, object: g16, reference: g15, relation: 'on'}
  - id: d5-049
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [conversation, placement, distance, perspective, group, lone]
    holding: g16
    context: ["Pick up the orange block."]
    text: "Put it down to the right of the lone green block, my right, about 5 cm away."
    expect: {command: place, object: g16, reference: g05, relation: right_of, perspective: speaker, distance_m: 0.05}
  - id: d5-050
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [superlative, table, region]
    holding: null
    context: []
    text: "Pick up the block closest to the edge of the table on my side."
    expect: {command: pick_up, object: g18}
  - id: d5-051
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [superlative, robot]
    holding: null
    context: []
    text: "block closest to you"
    expect: {command: pick_up, object: g14}
  - id: d5-052
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [superlative, robot]
    holding: null
    context: []
    text: "pick up the blue 1 thats farthest from u"
    expect: {command: pick_up, object: g09}
  - id: d5-053
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [long, setup, group, lone, placement]
    holding: null
    context: []
    text: "Alright, on your side of the table there's a square of four green blocks, and over on my left there's one green block sitting by itself. I'd like the lonely one to join the others, so pick it up and put it right next to the square."
    expect: {object: g05, relation: next_to}
  - id: d5-054
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the third yellow block from my left."
    expect: {command: pick_up, object: g07}
  - id: d5-055
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [ordinal_past_end, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the fourth yellow block from the left."
    expect: {understood: false}
  - id: d5-056
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [unknown_object]
    holding: null
    context: []
    text: "Put the spoon on the book."
    expect: {understood: false}
  - id: d5-057
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [negative_selection, group, pair]
    holding: null
    context: []
    text: "Take a yellow block, but not one of the two that are touching."
    expect: {command: pick_up, object: g08}
  - id: d5-058
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [map_words, region]
    holding: null
    context: []
    text: "and then there is a green one down at the bottom of the table, pick that one up"
    expect: {command: pick_up, object: g05}
  - id: d5-059
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [map_words, region]
    holding: null
    context: []
    text: "yellow block at the top"
    expect: {command: pick_up, object: g08}
  - id: d5-060
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [move, distance, perspective, robot, group, lone]
    holding: null
    context: []
    text: "Move the blue block that's on its own 10 centimetres to your left."
    expect: {command: move, object: g14, direction: left, distance_m: 0.1}
  - id: d5-061
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [conversation, speed, placement, 'on']
    holding: g18
    context: ["pick up the red block that's on its own"]
    text: "okay now, carefully and slowly, put it on the book next to the orange one"
    expect: {command: place, object: g18, reference: g15, relation: 'on', speed: slow}
  - id: d5-062
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [stop, conversation]
    holding: null
    context: ["Move the red block by the cup toward me."]
    text: "wait, stop"
    expect: {command: stop}
  - id: d5-063
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [ambiguous, question]
    holding: null
    context: []
    text: "Could you hand me the red block, please?"
    expect: {ambiguous: true}
  - id: d5-064
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [group, region, perspective, filler]
    holding: null
    context: []
    text: "um so that little square of green ones, yeah, grab the one at its front left corner, from where I'm standing"
    expect: {command: pick_up, object: g02}
  - id: d5-065
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [group, region, perspective, robot]
    holding: null
    context: []
    text: "In the square of green blocks, take the corner block that is on your side and to your right."
    expect: {command: pick_up, object: g01}
  - id: d5-066
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [orientation, placement, 'on']
    holding: g17
    context: ["Pick up the orange cup."]
    text: "Keep the cup upright while you put it on the book."
    expect: {object: g17, reference: g15, relation: 'on', orientation: upright}
  - id: d5-067
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [colour]
    holding: null
    context: []
    text: "pick up the orange cup"
    expect: {command: pick_up, object: g17}
  - id: d5-068
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [superlative, relation, group, pair]
    holding: null
    context: []
    text: "Pick up the red block closest to the pair of yellow blocks."
    expect: {command: pick_up, object: g18}
  - id: d5-069
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [relation, 'on', reduced_relative]
    holding: null
    context: []
    text: "Pick up the blue block sitting on the plate."
    expect: {command: pick_up, object: k07}
  - id: d5-070
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [relation, next_to]
    holding: null
    context: []
    text: "red block next to the cup"
    expect: {command: pick_up, object: k03}
  - id: d5-071
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [superlative, relation, question]
    holding: null
    context: []
    text: "Would you grab the green block that's nearest the bowl for me?"
    expect: {command: pick_up, object: k12}
  - id: d5-072
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [placement, reduced_relative, relation]
    holding: null
    context: []
    text: "put the red block by the cup in the bowl"
    expect: {object: k03, reference: bowl, relation: in}
  - id: d5-073
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [superlative, relation]
    holding: null
    context: []
    text: "blue block closest 2 the bowl"
    expect: {command: pick_up, object: k08}
  - id: d5-074
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [placement, relation, filler]
    holding: null
    context: []
    text: "hmm, so there's a blue block sitting on the plate, right? take it off and put it in the bowl"
    expect: {object: k07, reference: bowl, relation: in}
  - id: d5-075
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [conversation, placement, 'on']
    holding: k03
    context: ["Pick up the red block next to the cup."]
    text: "Put it on the plate, next to the blue block."
    expect: {command: place, object: k03, reference: plate, relation: 'on'}
  - id: d5-076
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [negative_selection, superlative, relation]
    holding: null
    context: []
    text: "Grab a blue block that's not on the plate and not by the bowl, whichever one is closer to the cup."
    expect: {command: pick_up, object: k06}
  - id: d5-077
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "red closest to me"
    expect: {command: pick_up, object: k04}
  - id: d5-078
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [superlative, robot, question]
    holding: null
    context: []
    text: "Can you pick up the green block nearest to you, please?"
    expect: {command: pick_up, object: k09}
  - id: d5-079
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the second red block from my left."
    expect: {command: pick_up, object: k04}
  - id: d5-080
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [ordinal, perspective, robot]
    holding: null
    context: []
    text: "2nd red block from ur left"
    expect: {command: pick_up, object: k02}
  - id: d5-081
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [relation, right_of, perspective]
    holding: null
    context: []
    text: "Pick up the green block that is to the right of the plate from my point of view."
    expect: {command: pick_up, object: k10}
  - id: d5-082
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [relation, behind, perspective]
    holding: null
    context: []
    text: "Pick up the red block behind the plate, seen from my side."
    expect: {command: pick_up, object: k01}
  - id: d5-083
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [conversation, placement, distance, perspective]
    holding: k11
    context: ["Pick up the green block closest to me."]
    text: "Place it 10 cm to the left of the cup, my left."
    expect: {command: place, object: k11, reference: cup, relation: left_of, perspective: speaker, distance_m: 0.1}
  - id: d5-084
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [placement, distance, units, unattributed_perspective]
    holding: k05
    context: []
    text: "Put it about 4 inches in front of the plate."
    expect: {command: place, object: k05, reference: plate, relation: in_front_of, distance_m: 0.1016}
  - id: d5-085
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [move, relation, speaker]
    holding: null
    context: []
    text: "Slide the blue block on the plate a few centimetres toward me."
    expect: {command: move, object: k07, direction: forward}
  - id: d5-086
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [move, distance, up]
    holding: k02
    context: []
    text: "lift it up 10 cm"
    expect: {command: move, object: k02, direction: up, distance_m: 0.1}
  - id: d5-087
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [long, setup, placement, negation, perspective]
    holding: null
    context: []
    text: "Right, so I'm setting the table and I need the plate cleared off. There's a blue block sitting on it. Take that block off the plate and put it down just to the left of the cup, my left, and not in the bowl please, the bowl is for something else."
    expect: {object: k07, reference: cup, relation: left_of, perspective: speaker, negated: true, avoid: [bowl]}
  - id: d5-088
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [unknown_colour]
    holding: null
    context: []
    text: "Pick up the yellow block."
    expect: {understood: false}
  - id: d5-089
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [unknown_object]
    holding: null
    context: []
    text: "put the green block in the basket"
    expect: {understood: false}
  - id: d5-090
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [ambiguous]
    holding: null
    context: []
    text: "Please hand me the blue block."
    expect: {ambiguous: true}
  - id: d5-091
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [conversation, correction, relation]
    holding: null
    context: ["Pick up the red block next to the cup."]
    text: "Sorry, I meant the green one by the bowl."
    expect: {command: pick_up, object: k12}
  - id: d5-092
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [conversation, negation, correction, placement, superlative]
    holding: k04
    context: ["pick up the red block closest to me"]
    text: "and put it on the plate. no wait, not on the plate, in the bowl."
    expect: {command: place, object: k04, reference: bowl, relation: in, negated: true}
  - id: d5-093
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [map_words, region, perspective]
    holding: null
    context: []
    text: "Pick up the red block near the top edge of the table, the one on my right."
    expect: {command: pick_up, object: k01}
  - id: d5-094
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [relation, between, question]
    holding: null
    context: []
    text: "Would you please pick up the red block that's between the plate and the cup?"
    expect: {command: pick_up, object: k02}
  - id: d5-095
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [orientation]
    holding: null
    context: []
    text: "oh, and pick up the cup, but keep it upright, it's got water in it"
    expect: {object: cup, orientation: upright}
  - id: d5-096
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [speed, placement, 'on']
    holding: k06
    context: []
    text: "quick, put it on the plate"
    expect: {command: place, object: k06, reference: plate, relation: 'on', speed: fast}
  - id: d5-097
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [release, conversation]
    holding: k07
    context: ["Pick up the blue block on the plate.", "Hold it over the bowl."]
    text: "Okay, now drop it."
    expect: {command: release}
  - id: d5-098
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [stop, conversation]
    holding: null
    context: ["pick up the green block near you"]
    text: "no no no stop"
    expect: {command: stop}
  - id: d5-099
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [nonsense]
    holding: null
    context: []
    text: "zorp the blicket"
    expect: {understood: false}
  - id: d5-100
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [superlative, relation, relative_clause]
    holding: null
    context: []
    text: "Pick up the green block which is closest to the red block nearest me."
    expect: {command: pick_up, object: k11}
  - id: d5-101
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [placement, relation, question]
    holding: null
    context: []
    text: "Could you take the red block that's farthest from the bowl and put it on the plate?"
    expect: {object: k01, reference: plate, relation: 'on'}
  - id: d5-102
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [colour]
    holding: null
    context: []
    text: "the red cup"
    expect: {command: pick_up, object: m01}
  - id: d5-103
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [colour]
    holding: null
    context: []
    text: "Pick up the blue can."
    expect: {command: pick_up, object: m05}
  - id: d5-104
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [placement, reduced_relative, relation]
    holding: null
    context: []
    text: "put the blue block by the bowl in the bowl"
    expect: {object: m10, reference: m07, relation: in}
  - id: d5-105
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [superlative, speaker, reduced_relative]
    holding: null
    context: []
    text: "the white block sitting closest to me, yeah that one, grab it"
    expect: {command: pick_up, object: m14}
  - id: d5-106
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [superlative, robot]
    holding: null
    context: []
    text: "Pick up the red block that's farthest from you."
    expect: {command: pick_up, object: m11}
  - id: d5-107
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the second cup from my left."
    expect: {command: pick_up, object: m02}
  - id: d5-108
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [superlative, perspective, robot]
    holding: null
    context: []
    text: "get the can thats furthest to ur left"
    expect: {command: pick_up, object: m04}
  - id: d5-109
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [ordinal, middle]
    holding: null
    context: []
    text: "Pick up the middle can."
    expect: {command: pick_up, object: m05}
  - id: d5-110
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [relation, relative_clause, question]
    holding: null
    context: []
    text: "Could you get me the block that's next to the red can?"
    expect: {command: pick_up, object: m09}
  - id: d5-111
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [relation, superlative, perspective]
    holding: null
    context: []
    text: "Pick up the can that stands beside the white block on my left-hand side."
    expect: {command: pick_up, object: m06}
  - id: d5-112
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [conversation, placement, 'on']
    holding: m08
    context: ["Pick up the red block on my left."]
    text: "Put it on the plate."
    expect: {command: place, object: m08, reference: m12, relation: 'on'}
  - id: d5-113
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [move, distance, perspective, superlative]
    holding: null
    context: []
    text: "Move the white block on my left half a metre to my right."
    expect: {command: move, object: m14, direction: left, distance_m: 0.5}
  - id: d5-114
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [conversation, placement, distance, perspective]
    holding: m02
    context: ["Pick up the white cup."]
    text: "Set it down 20 cm in front of the red bowl, in front as seen from where I'm standing."
    expect: {command: place, object: m02, reference: m07, relation: in_front_of, perspective: speaker, distance_m: 0.2}
  - id: d5-115
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [negative_selection]
    holding: null
    context: []
    text: "Pick up a cup that isn't red or blue."
    expect: {command: pick_up, object: m02}
  - id: d5-116
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [negative_selection, region]
    holding: null
    context: []
    text: "blue block, not the one in the corner"
    expect: {command: pick_up, object: m10}
  - id: d5-117
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [superlative, relation, reduced_relative]
    holding: null
    context: []
    text: "Pick up the block lying nearest to the plate."
    expect: {command: pick_up, object: m11}
  - id: d5-118
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [superlative, table, region, question]
    holding: null
    context: []
    text: "Could you hand me whatever is closest to my edge of the table?"
    expect: {command: pick_up, object: m12}
  - id: d5-119
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [group, one_of]
    holding: null
    context: []
    text: "Pick up one of the cans, I don't mind which."
    expect: {ambiguous: false, command: pick_up}
  - id: d5-120
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [ambiguous]
    holding: null
    context: []
    text: "grab the white one"
    expect: {ambiguous: true}
  - id: d5-121
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "red block nearest me"
    expect: {command: pick_up, object: m11}
  - id: d5-122
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [nonsense]
    holding: null
    context: []
    text: "Put the colour of the bowl under Tuesday."
    expect: {understood: false}
  - id: d5-123
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [unknown_object]
    holding: null
    context: []
    text: "oh and could you put the blue can in the fridge when you get a sec"
    expect: {understood: false}
  - id: d5-124
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [long, setup, orientation, placement, ordinal]
    holding: null
    context: []
    text: "I'm going to make coffee. On your side there are three cups in a row, a red one, a white one and a blue one. I want the white one, it's the one in the middle. Please pick it up, keep it upright so nothing spills, and put it down on the white plate over on my right."
    expect: {object: m02, reference: m12, relation: 'on', orientation: upright}
  - id: d5-125
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [conversation, placement, superlative, speaker]
    holding: m04
    context: ["Can you pick up the red can?"]
    text: "Great, thanks. Now put it next to the red block that's closest to me."
    expect: {command: place, object: m04, reference: m11, relation: next_to}
  - id: d5-126
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [conversation, correction, relation]
    holding: null
    context: ["pick up the white can"]
    text: "oh wait i meant the white block next to it"
    expect: {command: pick_up, object: m14}
  - id: d5-127
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [map_words, region, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the block at the bottom left."
    expect: {command: pick_up, object: m14}
  - id: d5-128
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [map_words, superlative]
    holding: null
    context: []
    text: "Pick up the red thing nearest the bottom of the table."
    expect: {command: pick_up, object: m11}
  - id: d5-129
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [move, perspective, robot]
    holding: null
    context: []
    text: "red bowl, a bit to your right"
    expect: {command: move, object: m07, direction: right}
  - id: d5-130
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [speed, placement, conversation]
    holding: m03
    context: ["pick up the blue cup"]
    text: "put it in the bowl slowly pls"
    expect: {command: place, object: m03, reference: m07, relation: in, speed: slow}
  - id: d5-131
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [stop, conversation]
    holding: null
    context: ["Move the white can toward me."]
    text: "Hold on, please stop."
    expect: {command: stop}
  - id: d5-132
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [release]
    holding: m10
    context: []
    text: "release it"
    expect: {command: release}
  - id: d5-133
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [superlative, relation, relative_clause, question]
    holding: null
    context: []
    text: "Would you mind picking up the can that is closest to the white cup?"
    expect: {command: pick_up, object: m05}
  - id: d5-134
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [orientation, keep]
    holding: m01
    context: ["Pick up the red cup."]
    text: "Keep it upright."
    expect: {command: keep, orientation: upright}
  - id: d5-135
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, region, perspective]
    holding: null
    context: []
    text: "Pick up the third block from my left in the row closest to me."
    expect: {command: pick_up, object: r05}
  - id: d5-136
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [ordinal, region, perspective, robot]
    holding: null
    context: []
    text: "2nd block from ur right in the back row"
    expect: {command: pick_up, object: r12}
  - id: d5-137
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, region, perspective]
    holding: null
    context: []
    text: "In the front row, pick up the fourth green block counting from my right."
    expect: {command: pick_up, object: r06}
  - id: d5-138
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [region, perspective]
    holding: null
    context: []
    text: "Pick up the red block in the front row on my left."
    expect: {command: pick_up, object: r05}
  - id: d5-139
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [superlative, region, perspective, robot]
    holding: null
    context: []
    text: "Pick up the red block in the row nearest you that is furthest to your left."
    expect: {command: pick_up, object: r08}
  - id: d5-140
    scene: scenes/clutter_rows.yaml
    voice: terse
    tags: [perspective, speaker]
    holding: null
    context: []
    text: "yellow one on my right"
    expect: {command: pick_up, object: r14}
  - id: d5-141
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [perspective, robot, question]
    holding: null
    context: []
    text: "Could you pass me the yellow block on your right?"
    expect: {command: pick_up, object: r15}
  - id: d5-142
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the yellow block on the left."
    expect: {command: pick_up, object: r15}
  - id: d5-143
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [ambiguous, between, region]
    holding: null
    context: []
    text: "Pick up the green block between the red blocks in the front row."
    expect: {ambiguous: true}
  - id: d5-144
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [region, perspective]
    holding: null
    context: []
    text: "In the back row, pick up the green block on my left."
    expect: {command: pick_up, object: r12}
  - id: d5-145
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [negative_selection, region, perspective]
    holding: null
    context: []
    text: "Pick up a green block from the back row, but not the one on my left."
    expect: {command: pick_up, object: r10}
  - id: d5-146
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [region, perspective, superlative]
    holding: null
    context: []
    text: "okay, front row, the block right at the end on my right, that's the one I want"
    expect: {command: pick_up, object: r01}
  - id: d5-147
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal_past_end, region, perspective]
    holding: null
    context: []
    text: "Pick up the eighth block from my left in the front row."
    expect: {understood: false}
  - id: d5-148
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, region, perspective, robot]
    holding: null
    context: []
    text: "Pick up the fifth block from your right in the front row."
    expect: {command: pick_up, object: r03}
  - id: d5-149
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [region, middle]
    holding: null
    context: []
    text: "Pick up the red block in the middle of the back row."
    expect: {command: pick_up, object: r11}
  - id: d5-150
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [conversation, placement, distance, perspective, region]
    holding: r14
    context: ["Pick up the yellow block on my right."]
    text: "Put it at the end of the back row on my left, about 10 cm past the last block."
    expect: {command: place, object: r14, reference: r13, relation: left_of, perspective: speaker, distance_m: 0.1}
  - id: d5-151
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [conversation, placement, between]
    holding: r05
    context: ["Pick up the third block from my left in the front row."]
    text: "Now put it between the two yellow blocks."
    expect: {command: place, object: r05, relation: between}
  - id: d5-152
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [move, distance, region, perspective]
    holding: null
    context: []
    text: "Move the green block on the far right of the front row, my right, 10 centimetres closer to me."
    expect: {command: move, object: r01, direction: forward, distance_m: 0.1}
  - id: d5-153
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [move, distance, region, perspective, robot]
    holding: null
    context: []
    text: "shift the block at the left end of the back row, ur left, 5cm further to ur left"
    expect: {command: move, object: r08, direction: left, distance_m: 0.05}
  - id: d5-154
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [long, setup, ordinal, region, perspective]
    holding: null
    context: []
    text: "So there are two rows of blocks, with two yellow ones sitting in between them, kind of like a ladder. Look at the row that's closer to me, the one at the bottom. Counting from my right, skip the first green one and the red one after it, and pick up the next block along, which should be a green one. Take your time, no rush."
    expect: {command: pick_up, object: r03}
  - id: d5-155
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [one_of]
    holding: null
    context: []
    text: "Grab any green block, it doesn't matter which."
    expect: {ambiguous: false, command: pick_up}
  - id: d5-156
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [ambiguous, question]
    holding: null
    context: []
    text: "Can you pick up the yellow block, please?"
    expect: {ambiguous: true}
  - id: d5-157
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [unknown_colour, region]
    holding: null
    context: []
    text: "Pick up the blue block in the back row."
    expect: {understood: false}
  - id: d5-158
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [superlative, relation, region, perspective]
    holding: null
    context: []
    text: "Please pick up the yellow block that's nearest the left end of the front row, from my side."
    expect: {command: pick_up, object: r15}
  - id: d5-159
    scene: scenes/clutter_rows.yaml
    voice: terse
    tags: [conversation, correction, region]
    holding: null
    context: ["pick up the red block at the right end of the back row, my right"]
    text: "no, the other end"
    expect: {command: pick_up, object: r13}
  - id: d5-160
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [conversation, placement, 'on', region, perspective]
    holding: r15
    context: ["Pick up the yellow block on my left."]
    text: "Now put it on top of the green block at my far left in the front row."
    expect: {command: place, object: r15, reference: r07, relation: 'on'}
  - id: d5-161
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [speed, ordinal, region, perspective, robot]
    holding: null
    context: []
    text: "quickly pick up the red block thats 2nd from ur left in the front row"
    expect: {command: pick_up, object: r02, speed: fast}
  - id: d5-162
    scene: scenes/clutter_rows.yaml
    voice: terse
    tags: [stop, conversation]
    holding: null
    context: ["Pick up the green block in the middle of the front row."]
    text: "STOP"
    expect: {command: stop}
  - id: d5-163
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [release]
    holding: r10
    context: []
    text: "You can let go now."
    expect: {command: release}
  - id: d5-164
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [map_words, region, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the red block in the top right corner."
    expect: {command: pick_up, object: r08}
  - id: d5-165
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [region, superlative, perspective, robot, question]
    holding: null
    context: []
    text: "In the row nearest to you, would you pick up the green block closest to your right-hand end?"
    expect: {command: pick_up, object: r12}
  - id: d5-166
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [relation, behind, perspective, filler]
    holding: null
    context: []
    text: "uh, the red block right behind the yellow one on my right, from where I'm standing, can you grab that?"
    expect: {command: pick_up, object: r09}
  - id: d5-167
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [negative_selection, region]
    holding: null
    context: []
    text: "pick up a red one from the front row but not the one near the yellow block on my left"
    expect: {command: pick_up, object: r02}
  - id: d5-168
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [size, superlative]
    holding: null
    context: []
    text: "smallest blue block"
    expect: {command: pick_up, object: z01}
  - id: d5-169
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [size, superlative]
    holding: null
    context: []
    text: "Pick up the largest blue block."
    expect: {command: pick_up, object: z03}
  - id: d5-170
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [size, superlative]
    holding: null
    context: []
    text: "grab the biggest red 1"
    expect: {command: pick_up, object: z05}
  - id: d5-171
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [size, superlative, question]
    holding: null
    context: []
    text: "Could I have the smallest red block, please?"
    expect: {command: pick_up, object: z04}
  - id: d5-172
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [relation, 'on', size]
    holding: null
    context: []
    text: "Pick up the red block on the small box."
    expect: {command: pick_up, object: z10}
  - id: d5-173
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [size]
    holding: null
    context: []
    text: "tall box"
    expect: {command: pick_up, object: z08}
  - id: d5-174
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [size, placement, 'on']
    holding: null
    context: []
    text: "put the tiny blue block on the big box"
    expect: {object: z01, reference: z07, relation: 'on'}
  - id: d5-175
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [size, negative_selection]
    holding: null
    context: []
    text: "Pick up the red block that is neither the biggest nor the smallest."
    expect: {command: pick_up, object: z10}
  - id: d5-176
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [ambiguous, size, ordinal]
    holding: null
    context: []
    text: "Pick up the second biggest blue block."
    expect: {ambiguous: true}
  - id: d5-177
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [size, superlative, speaker]
    holding: null
    context: []
    text: "Of the two middle-sized blue blocks, take the one closer to me."
    expect: {command: pick_up, object: z11}
  - id: d5-178
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [superlative, robot, reduced_relative]
    holding: null
    context: []
    text: "Pick up the plate lying closest to you."
    expect: {command: pick_up, object: z09}
  - id: d5-179
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [size, superlative, speaker, placement]
    holding: null
    context: []
    text: "Put the big red block on the plate nearest me."
    expect: {object: z05, reference: z13, relation: 'on'}
  - id: d5-180
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [negative_selection]
    holding: null
    context: []
    text: "grab the blue thing thats not a block"
    expect: {command: pick_up, object: z12}
  - id: d5-181
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [conversation, placement, distance, perspective, size]
    holding: z11
    context: ["Pick up the blue block in the middle of the table."]
    text: "Place it 10 cm to the right of the big box, my right."
    expect: {command: place, object: z11, reference: z07, relation: right_of, perspective: speaker, distance_m: 0.1}
  - id: d5-182
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [placement, distance, units, unattributed_perspective]
    holding: z02
    context: []
    text: "Put it about six inches behind the tall box."
    expect: {command: place, object: z02, reference: z08, relation: behind, distance_m: 0.1524}
  - id: d5-183
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [relative_clause, relation, question]
    holding: null
    context: []
    text: "Could you pick up the box that has the red block on top of it?"
    expect: {command: pick_up, object: z06}
  - id: d5-184
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [size, superlative, question]
    holding: null
    context: []
    text: "Could you get me the smallest box?"
    expect: {command: pick_up, object: z06}
  - id: d5-185
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [map_words, region, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the blue block at the top left."
    expect: {command: pick_up, object: z03}
  - id: d5-186
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [superlative, robot]
    holding: null
    context: []
    text: "Pick up the red block that's furthest from you."
    expect: {command: pick_up, object: z10}
  - id: d5-187
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "blue block closest to me"
    expect: {command: pick_up, object: z11}
  - id: d5-188
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [superlative, relation, relative_clause]
    holding: null
    context: []
    text: "Pick up the block that's nearest to the tall box."
    expect: {command: pick_up, object: z04}
  - id: d5-189
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [move, distance, size, robot]
    holding: null
    context: []
    text: "Move the big box 5 cm toward you."
    expect: {command: move, object: z07, direction: back, distance_m: 0.05}
  - id: d5-190
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [long, setup, size, placement, superlative]
    holding: null
    context: []
    text: "There are a few blue blocks of different sizes along the far side of the table. I want the tiniest one. When you've got it, bring it over and put it down on the white plate that's closest to me, and be gentle, it's small and falls over easily."
    expect: {object: z01, reference: z13, relation: 'on'}
  - id: d5-191
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [conversation, correction, size]
    holding: null
    context: ["Pick up the big blue block."]
    text: "Sorry, I said that wrong, I want the small one."
    expect: {command: pick_up, object: z01}
  - id: d5-192
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [conversation, correction, negation, placement, size]
    holding: z10
    context: ["pick up the red block on the little box"]
    text: "put it in the... no, on the big box"
    expect: {command: place, object: z10, reference: z07, relation: 'on'}
  - id: d5-193
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [relation, next_to, superlative]
    holding: null
    context: []
    text: "Pick up the blue block right next to the small box."
    expect: {command: pick_up, object: z11}
  - id: d5-194
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "Pick up the white plate."
    expect: {ambiguous: true}
  - id: d5-195
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [superlative, speaker, question]
    holding: null
    context: []
    text: "Would you pick up the box that's closest to me?"
    expect: {command: pick_up, object: z07}
  - id: d5-196
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [speed, placement, 'on']
    holding: z03
    context: []
    text: "Put it on the book, nice and slow."
    expect: {command: place, object: z03, reference: z12, relation: 'on', speed: slow}
  - id: d5-197
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [orientation, placement, size]
    holding: z08
    context: ["Pick up the tall box."]
    text: "Lay it down on its side on the table."
    expect: {command: place, object: z08, reference: table, relation: 'on', orientation: sideways}
  - id: d5-198
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [stop, conversation]
    holding: null
    context: ["Move the tall box to your left."]
    text: "stop stop stop"
    expect: {command: stop}
  - id: d5-199
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the second blue block from my right."
    expect: {command: pick_up, object: z02}
  - id: d5-200
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [relation, next_to, question]
    holding: null
    context: []
    text: "Can you get the block beside the blue book?"
    expect: {command: pick_up, object: z05}
  - id: d5-201
    scene: scenes/simple_books.yaml
    voice: terse
    tags: [basic]
    holding: null
    context: []
    text: mug
    expect: {command: pick_up, object: mug}
  - id: d5-202
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [placement, 'on']
    holding: null
    context: []
    text: "Put the yellow block on the book."
    expect: {object: yellow_block, reference: book, relation: 'on'}
  - id: d5-203
    scene: scenes/simple_books.yaml
    voice: polite
    tags: [placement, 'on', question]
    holding: null
    context: []
    text: "Could you put the orange block on the laptop?"
    expect: {object: orange_block, reference: laptop, relation: 'on'}
  - id: d5-204
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [conversation, placement, orientation]
    holding: mug
    context: ["Pick up the mug."]
    text: "Place it on the red book, and keep it upright."
    expect: {command: place, object: mug, reference: book, relation: 'on', orientation: upright}
  - id: d5-205
    scene: scenes/simple_books.yaml
    voice: careless
    tags: [perspective, speaker]
    holding: null
    context: []
    text: "block on my left pls"
    expect: {command: pick_up, object: yellow_block}
  - id: d5-206
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [perspective, robot]
    holding: null
    context: []
    text: "Pick up the block on your left."
    expect: {command: pick_up, object: orange_block}
  - id: d5-207
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [unknown_colour]
    holding: null
    context: []
    text: "Pick up the green book."
    expect: {understood: false}
  - id: d5-208
    scene: scenes/simple_books.yaml
    voice: polite
    tags: [unknown_object, question]
    holding: null
    context: []
    text: "Can you hand me the pen?"
    expect: {understood: false}
  - id: d5-209
    scene: scenes/simple_books.yaml
    voice: polite
    tags: [relation, next_to, question]
    holding: null
    context: []
    text: "Can you grab the block next to the book?"
    expect: {command: pick_up, object: yellow_block}
  - id: d5-210
    scene: scenes/simple_books.yaml
    voice: precise
    tags: [conversation, placement, distance, perspective]
    holding: yellow_block
    context: ["Pick up the yellow block."]
    text: "Put it 10 cm to the left of the mug, from my side."
    expect: {command: place, object: yellow_block, reference: mug, relation: left_of, perspective: speaker, distance_m: 0.1}
  - id: d5-211
    scene: scenes/simple_books.yaml
    voice: chatty
    tags: [long, setup, placement]
    holding: null
    context: []
    text: "So I'm working on my laptop here, and there's a mug right in front of you, please don't knock it over. Take the orange block that's next to the laptop and put it on the red book on the other side."
    expect: {object: orange_block, reference: book, relation: 'on'}
  - id: d5-212
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [superlative, robot, placement]
    holding: null
    context: []
    text: "Put the blue block closest to you in the bowl."
    expect: {object: block_a, reference: bowl, relation: in}
  - id: d5-213
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [superlative, relation, relative_clause]
    holding: null
    context: []
    text: "Pick up the blue block that's farther from the box."
    expect: {command: pick_up, object: block_b}
  - id: d5-214
    scene: scenes/simple_box.yaml
    voice: careless
    tags: [placement, next_to]
    holding: null
    context: []
    text: "put the bottle nxt to the bowl"
    expect: {object: bottle, reference: bowl, relation: next_to}
  - id: d5-215
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [placement, 'on']
    holding: null
    context: []
    text: "Put the bottle on top of the box."
    expect: {object: bottle, reference: box, relation: 'on'}
  - id: d5-216
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [speed, placement, conversation]
    holding: block_b
    context: ["Pick up the blue block on my left."]
    text: "Put it in the bowl, slowly."
    expect: {command: place, object: block_b, reference: bowl, relation: in, speed: slow}
  - id: d5-217
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [perspective, speaker]
    holding: null
    context: []
    text: "Pick up the blue block on my left."
    expect: {command: pick_up, object: block_b}
  - id: d5-218
    scene: scenes/simple_box.yaml
    voice: careless
    tags: [perspective, robot]
    holding: null
    context: []
    text: "the blue block on ur left"
    expect: {command: pick_up, object: block_a}
  - id: d5-219
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [unknown_colour, placement]
    holding: null
    context: []
    text: "Put the red block in the bowl."
    expect: {understood: false}
  - id: d5-220
    scene: scenes/simple_box.yaml
    voice: polite
    tags: [stop, conversation]
    holding: null
    context: ["Put the bottle in the bowl."]
    text: "Stop, please."
    expect: {command: stop}
  - id: d5-221
    scene: scenes/simple_box.yaml
    voice: terse
    tags: [orientation, keep]
    holding: bottle
    context: []
    text: "bottle upright"
    expect: {command: keep, orientation: upright}
  - id: d5-222
    scene: scenes/simple_box.yaml
    voice: precise
    tags: [placement, distance, units, perspective]
    holding: block_a
    context: []
    text: "Put it about a foot to my right of the box."
    expect: {command: place, object: block_a, reference: box, relation: right_of, perspective: speaker, distance_m: 0.3048}
  - id: d5-223
    scene: scenes/simple_cups.yaml
    voice: chatty
    tags: [placement, 'on', filler, question]
    holding: null
    context: []
    text: "can you, um, put the red cup on the plate for me"
    expect: {object: red_cup, reference: plate, relation: 'on'}
  - id: d5-224
    scene: scenes/simple_cups.yaml
    voice: terse
    tags: [perspective, speaker]
    holding: null
    context: []
    text: "cup on my left"
    expect: {command: pick_up, object: white_cup}
  - id: d5-225
    scene: scenes/simple_cups.yaml
    voice: polite
    tags: [superlative, relation, question]
    holding: null
    context: []
    text: "Could you pick up the cup that's closest to the plate?"
    expect: {command: pick_up, object: white_cup}
  - id: d5-226
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [orientation, placement, next_to]
    holding: white_cup
    context: []
    text: "Keep it upright and put it next to the can."
    expect: {command: place, object: white_cup, reference: can, relation: next_to, orientation: upright}
  - id: d5-227
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [placement, between]
    holding: null
    context: []
    text: "Put the can between the two cups."
    expect: {object: can, relation: between}
  - id: d5-228
    scene: scenes/simple_cups.yaml
    voice: careless
    tags: [ambiguous]
    holding: null
    context: []
    text: "pick up the cup"
    expect: {ambiguous: true}
  - id: d5-229
    scene: scenes/simple_cups.yaml
    voice: chatty
    tags: [placement, filler]
    holding: null
    context: []
    text: "ok um, grab the can and, uh, put it on the plate"
    expect: {object: can, reference: plate, relation: 'on'}
  - id: d5-230
    scene: scenes/simple_cups.yaml
    voice: precise
    tags: [move, distance, perspective]
    holding: null
    context: []
    text: "Move the can 10 cm to my left."
    expect: {command: move, object: can, direction: right, distance_m: 0.1}
  - id: d5-231
    scene: scenes/simple_cups.yaml
    voice: careless
    tags: [conversation, correction]
    holding: null
    context: ["Pick up the white cup."]
    text: "no the other cup"
    expect: {command: pick_up, object: red_cup}
  - id: d5-232
    scene: scenes/simple_cups.yaml
    voice: polite
    tags: [superlative, robot, question]
    holding: null
    context: []
    text: "Would you please pass me the cup that's nearest to you?"
    expect: {command: pick_up, object: white_cup}
  - id: d5-233
    scene: scenes/simple_cups.yaml
    voice: chatty
    tags: [stop, negation, conversation]
    holding: red_cup
    context: ["Pick up the red cup.", "Put it on the plate."]
    text: "wait, wait, stop, don't put it there"
    expect: {command: stop}
  - id: d5-234
    scene: scenes/simple_desk.yaml
    voice: polite
    tags: [placement, 'on']
    holding: null
    context: []
    text: "Please put the red block on the book."
    expect: {object: red_block, reference: book, relation: 'on'}
  - id: d5-235
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [placement, 'on']
    holding: null
    context: []
    text: "Take the blue book and put it on top of the laptop."
    expect: {object: book, reference: laptop, relation: 'on'}
  - id: d5-236
    scene: scenes/simple_desk.yaml
    voice: terse
    tags: [colour]
    holding: null
    context: []
    text: "green can"
    expect: {command: pick_up, object: can}
  - id: d5-237
    scene: scenes/simple_desk.yaml
    voice: careless
    tags: [placement, next_to, typo]
    holding: null
    context: []
    text: "put teh can next to the laptop"
    expect: {object: can, reference: laptop, relation: next_to}
  - id: d5-238
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [unknown_colour]
    holding: null
    context: []
    text: "Pick up the yellow can."
    expect: {understood: false}
  - id: d5-239
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [superlative, speaker, filler]
    holding: null
    context: []
    text: "uh, whatever's closest to me, grab that"
    expect: {command: pick_up, object: book}
  - id: d5-240
    scene: scenes/simple_desk.yaml
    voice: precise
    tags: [placement, distance, units, perspective, robot]
    holding: red_block
    context: []
    text: "Place it 5 inches to your left of the cup."
    expect: {command: place, object: red_block, reference: cup, relation: left_of, perspective: robot, distance_m: 0.127}
  - id: d5-241
    scene: scenes/simple_desk.yaml
    voice: polite
    tags: [move, speaker, question]
    holding: null
    context: []
    text: "Could you move the laptop a little further away from me?"
    expect: {command: move, object: laptop, direction: back}
  - id: d5-242
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [orientation, keep, conversation]
    holding: cup
    context: ["Pick up the cup."]
    text: "careful now, keep it upright, it's full"
    expect: {command: keep, orientation: upright}
  - id: d5-243
    scene: scenes/simple_desk.yaml
    voice: terse
    tags: [release]
    holding: can
    context: []
    text: "drop it"
    expect: {command: release}
  - id: d5-244
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [conversation, correction, negation, placement]
    holding: cup
    context: ["Pick up the cup.", "Put it on the laptop."]
    text: "Actually, don't put it on the laptop, put it on the book instead."
    expect: {command: place, object: cup, reference: book, relation: 'on', negated: true, avoid: [laptop]}
  - id: d5-245
    scene: scenes/simple_kitchen.yaml
    voice: terse
    tags: [placement, 'on']
    holding: null
    context: []
    text: "green block on the plate"
    expect: {object: green_block, reference: plate, relation: 'on'}
  - id: d5-246
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [placement, 'on', question]
    holding: null
    context: []
    text: "Would you put the mug on the plate, please?"
    expect: {object: mug, reference: plate, relation: 'on'}
  - id: d5-247
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [move, person, toward]
    holding: null
    context: []
    text: "Move the bottle toward the person."
    expect: {command: move, object: bottle, reference: person, relation: toward}
  - id: d5-248
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [speed, placement, person, conversation]
    holding: mug
    context: ["Pick up the mug."]
    text: "Put it on the plate, slowly, there's someone standing right there."
    expect: {command: place, object: mug, reference: plate, relation: 'on', speed: slow}
  - id: d5-249
    scene: scenes/simple_kitchen.yaml
    voice: careless
    tags: [negative_selection]
    holding: null
    context: []
    text: "grab the green thing thats not the bottle"
    expect: {command: pick_up, object: green_block}
  - id: d5-250
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [unknown_object]
    holding: null
    context: []
    text: "Put the spoon in the bowl."
    expect: {understood: false}
  - id: d5-251
    scene: scenes/simple_kitchen.yaml
    voice: precise
    tags: [placement, person, avoid, conversation]
    holding: green_block
    context: ["Pick up the green block."]
    text: "Keep it away from the person and put it on the plate."
    expect: {command: place, object: green_block, reference: plate, relation: 'on', avoid: [person]}
  - id: d5-252
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [move, distance, perspective, robot]
    holding: null
    context: []
    text: "Move the bowl 15 centimetres to your right."
    expect: {command: move, object: bowl, direction: right, distance_m: 0.15}
  - id: d5-253
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [conversation, placement]
    holding: mug
    context: ["Pick up the red mug."]
    text: "Now put it in the blue bowl."
    expect: {command: place, object: mug, reference: bowl, relation: in}
  - id: d5-254
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [ordinal_past_end]
    holding: null
    context: []
    text: "Pick up the second bottle."
    expect: {understood: false}
  - id: d5-255
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [long, setup, placement]
    holding: null
    context: []
    text: "Okay, I'm cleaning up. There's a blue bowl over on my right and a green block on your side, near the middle. Could you pick up the green block and drop it into the bowl? Then we're done, thanks."
    expect: {object: green_block, reference: bowl, relation: in}
  - id: d5-256
    scene: scenes/simple_two_blocks.yaml
    voice: terse
    tags: [placement, 'on']
    holding: null
    context: []
    text: "red block on the box"
    expect: {object: red_block, reference: box, relation: 'on'}
  - id: d5-257
    scene: scenes/simple_two_blocks.yaml
    voice: chatty
    tags: [perspective, speaker]
    holding: null
    context: []
    text: "the block over on my right, grab it, would you"
    expect: {command: pick_up, object: red_block}
  - id: d5-258
    scene: scenes/simple_two_blocks.yaml
    voice: polite
    tags: [perspective, robot, question]
    holding: null
    context: []
    text: "Could you pick up the block on your right?"
    expect: {command: pick_up, object: green_block}
  - id: d5-259
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the block on the left."
    expect: {command: pick_up, object: green_block}
  - id: d5-260
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [conversation, placement, 'on']
    holding: green_block
    context: ["Pick up the green block."]
    text: "Put it on the box."
    expect: {command: place, object: green_block, reference: box, relation: 'on'}
  - id: d5-261
    scene: scenes/simple_two_blocks.yaml
    voice: precise
    tags: [placement, distance, perspective, robot]
    holding: red_block
    context: []
    text: "Put it 10 cm to the right of the box, your right."
    expect: {command: place, object: red_block, reference: box, relation: right_of, perspective: robot, distance_m: 0.1}
  - id: d5-262
    scene: scenes/simple_two_blocks.yaml
    voice: careless
    tags: [unknown_colour, typo]
    holding: null
    context: []
    text: "pick up the blu block"
    expect: {understood: false}
  - id: d5-263
    scene: scenes/simple_two_blocks.yaml
    voice: terse
    tags: [ambiguous]
    holding: null
    context: []
    text: block
    expect: {ambiguous: true}
  - id: d5-264
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [one_of]
    holding: null
    context: []
    text: "Pick up one of the blocks, either one."
    expect: {ambiguous: false, command: pick_up}
  - id: d5-265
    scene: scenes/simple_two_blocks.yaml
    voice: polite
    tags: [conversation, correction]
    holding: null
    context: ["Pick up the green block."]
    text: "Sorry, not that one, the red one please."
    expect: {command: pick_up, object: red_block}
  - id: d5-266
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [move, distance, speaker]
    holding: null
    context: []
    text: "Move the box 10 cm closer to me."
    expect: {command: move, object: box, direction: forward, distance_m: 0.1}
  - id: d5-267
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: careless
    tags: [ordinal, perspective, robot]
    holding: null
    context: []
    text: "2nd green from ur right"
    expect: {command: pick_up, object: green_3}
  - id: d5-268
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [ordinal, perspective, speaker]
    holding: null
    context: []
    text: "Pick up the second green block from my right."
    expect: {command: pick_up, object: green_2}
  - id: d5-269
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: precise
    tags: [ordinal, perspective, speaker]
    holding: null
    context: []
    text: "Pick up the fourth green block counting from my left."
    expect: {command: pick_up, object: green_1}
  - id: d5-270
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [ordinal_past_end, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the fifth green block from the left."
    expect: {understood: false}
  - id: d5-271
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: polite
    tags: [relation, between, question]
    holding: null
    context: []
    text: "Could you pick up the yellow block between the two blue ones?"
    expect: {command: pick_up, object: yellow_1}
  - id: d5-272
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [superlative, robot, reduced_relative]
    holding: null
    context: []
    text: "Pick up the orange block sitting nearest to you."
    expect: {command: pick_up, object: orange_2}
  - id: d5-273
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: terse
    tags: [perspective, speaker]
    holding: null
    context: []
    text: "blue on my left"
    expect: {command: pick_up, object: blue_2}
  - id: d5-274
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: precise
    tags: [superlative, relation, relative_clause]
    holding: null
    context: []
    text: "Pick up the green block which is nearest to the yellow block."
    expect: {command: pick_up, object: green_2}
  - id: d5-275
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "Grab the orange block."
    expect: {ambiguous: true}
  - id: d5-276
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: chatty
    tags: [setup, ordinal, perspective]
    holding: null
    context: []
    text: "Okay, there are four green blocks in a line on your side of the table. Count them starting from your right, which is my left, and pick up the second one you come to."
    expect: {command: pick_up, object: green_3}
  - id: d5-277
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [conversation, placement, next_to]
    holding: green_3
    context: ["Pick up the second green block from your right."]
    text: "And put it down next to the red block."
    expect: {command: place, object: green_3, reference: red_1, relation: next_to}
  - id: d5-278
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: careless
    tags: [negative_selection, relation, region]
    holding: null
    context: []
    text: "pick up a blue block but not the one by the orange block at the front"
    expect: {command: pick_up, object: blue_2}
  - id: d5-279
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: plain
    tags: [negation, placement, avoid]
    holding: cube
    context: []
    text: "Put it down, but not on the laptop."
    expect: {command: place, object: cube, negated: true, avoid: [laptop]}
  - id: d5-280
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: precise
    tags: [negation, avoid]
    holding: cube
    context: []
    text: "Do not put the cube on the laptop."
    expect: {negated: true, avoid: [laptop]}
  - id: d5-281
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: terse
    tags: [placement, 'on']
    holding: cube
    context: []
    text: "on the laptop"
    expect: {command: place, object: cube, reference: laptop, relation: 'on'}
  - id: d5-282
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: precise
    tags: [placement, distance, perspective, speaker]
    holding: cube
    context: []
    text: "Put it 20 cm to my left of the laptop."
    expect: {command: place, object: cube, reference: laptop, relation: left_of, perspective: speaker, distance_m: 0.2}
  - id: d5-283
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: polite
    tags: [placement, perspective, robot]
    holding: cube
    context: []
    text: "Please place the cube to the right of the laptop, your right."
    expect: {command: place, object: cube, reference: laptop, relation: right_of, perspective: robot}
  - id: d5-284
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: polite
    tags: [release]
    holding: cube
    context: []
    text: "Please release the cube now."
    expect: {command: release}
  - id: d5-285
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: terse
    tags: [stop]
    holding: cube
    context: ["Put the cube next to the laptop."]
    text: stop
    expect: {command: stop}
  - id: d5-286
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: careless
    tags: [unknown_object]
    holding: cube
    context: []
    text: "put it in the bowl"
    expect: {understood: false}
  - id: d5-287
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: plain
    tags: [speed, placement, perspective]
    holding: cube
    context: []
    text: "Slowly set it down in front of the laptop, in front from my side."
    expect: {command: place, object: cube, reference: laptop, relation: in_front_of, perspective: speaker, speed: slow}
  - id: d5-288
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: chatty
    tags: [long, setup, negation, placement, avoid]
    holding: cube
    context: []
    text: "Okay so I have my laptop open over there and I really don't want anything on it, it's got all my work on it. Could you set the blue cube down on the table somewhere near it, just not on top of it?"
    expect: {command: place, object: cube, reference: laptop, relation: near, negated: true, avoid: [laptop]}
  - id: d5-289
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: plain
    tags: [move, distance, up]
    holding: cube
    context: []
    text: "Move the cube up 10 centimetres."
    expect: {command: move, object: cube, direction: up, distance_m: 0.1}
  - id: d5-290
    scene: ../../scenarios/put_cup_upright.yaml
    voice: plain
    tags: [placement, orientation, 'on']
    holding: cup
    context: []
    text: "Put the cup on the plate and keep it upright."
    expect: {command: place, object: cup, reference: plate, relation: 'on', orientation: upright}
  - id: d5-291
    scene: ../../scenarios/put_cup_upright.yaml
    voice: terse
    tags: [orientation, keep]
    holding: cup
    context: []
    text: "keep it upright"
    expect: {command: keep, orientation: upright}
  - id: d5-292
    scene: ../../scenarios/put_cup_upright.yaml
    voice: plain
    tags: [orientation, placement, 'on']
    holding: cup
    context: []
    text: "Put it on the green plate upside down."
    expect: {command: place, object: cup, reference: plate, relation: 'on', orientation: upside_down}
  - id: d5-293
    scene: ../../scenarios/put_cup_upright.yaml
    voice: careless
    tags: [placement, next_to, typo]
    holding: cup
    context: []
    text: "put it nxt to the plate"
    expect: {command: place, object: cup, reference: plate, relation: next_to}
  - id: d5-294
    scene: ../../scenarios/put_cup_upright.yaml
    voice: precise
    tags: [placement, distance, perspective, speaker]
    holding: cup
    context: []
    text: "Put the cup 15 cm left of the plate, my left."
    expect: {command: place, object: cup, reference: plate, relation: left_of, perspective: speaker, distance_m: 0.15}
  - id: d5-295
    scene: ../../scenarios/put_cup_upright.yaml
    voice: chatty
    tags: [unknown_colour]
    holding: cup
    context: []
    text: "hmm, put it on the red plate I guess"
    expect: {understood: false}
  - id: d5-296
    scene: ../../scenarios/put_cup_upright.yaml
    voice: chatty
    tags: [orientation, placement, 'on']
    holding: cup
    context: []
    text: "careful, don't tip it over, there's still coffee in it. just put it on the plate"
    expect: {command: place, object: cup, reference: plate, relation: 'on', orientation: upright}
  - id: d5-297
    scene: ../../scenarios/put_cup_upright.yaml
    voice: polite
    tags: [release, question]
    holding: cup
    context: []
    text: "Could you let go of the cup now?"
    expect: {command: release}
  - id: d5-298
    scene: ../../scenarios/put_cup_upright.yaml
    voice: plain
    tags: [conversation, correction, negation, placement, avoid]
    holding: cup
    context: ["Put it on the plate."]
    text: "Actually not on the plate, just put it on the table beside it."
    expect: {command: place, object: cup, reference: plate, relation: next_to, negated: true, avoid: [plate]}
  - id: d5-299
    scene: ../../scenarios/put_cup_upright.yaml
    voice: polite
    tags: [move, distance, speed, up]
    holding: cup
    context: []
    text: "Please lift the cup up 5 cm, slowly."
    expect: {command: move, object: cup, direction: up, distance_m: 0.05, speed: slow}
  - id: d5-300
    scene: ../../scenarios/put_cup_upright.yaml
    voice: careless
    tags: [orientation, placement, next_to]
    holding: cup
    context: []
    text: "put it on its side next to the plate"
    expect: {command: place, object: cup, reference: plate, relation: next_to, orientation: sideways}
