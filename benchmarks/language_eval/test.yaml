# The test half of the human-style language evaluation set (README.md). Written by split.py;
# never edit, move or re-split items (README.md says which fixes are allowed and lists them).
items:
- id: c1-002
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [filler, polite, superlative, anchor_speaker]
  holding: null
  context: []
  text: okay so um, could you grab the blue block that's closest to me?
  expect: {understood: true, command: pick_up, object: b15}
- id: c1-010
  scene: scenes/clutter_blocks_a.yaml
  voice: terse
  tags: [ambiguous]
  holding: null
  context: []
  text: pick up the red block
  expect: {ambiguous: true}
- id: c1-011
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: grab the purple block
  expect: {understood: false}
- id: c1-013
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [region]
  holding: null
  context: []
  text: pick up the yellow one at the back, on your side of the table
  expect: {understood: true, command: pick_up, object: b04}
- id: c1-015
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [map_words]
  holding: null
  context: []
  text: can you pick up the bottom red one
  expect: {understood: true, command: pick_up, object: b12}
- id: c1-016
  scene: scenes/clutter_blocks_a.yaml
  voice: precise
  tags: [between]
  holding: null
  context: []
  text: Pick up the yellow block between the green block and the blue block in the row nearest me.
  expect: {understood: true, command: pick_up, object: b14}
- id: c1-017
  scene: scenes/clutter_blocks_a.yaml
  voice: precise
  tags: [ordinal, perspective, group]
  holding: null
  context: []
  text: In the row closest to you, pick up the third block from my right.
  expect: {understood: true, command: pick_up, object: b03}
- id: c1-018
  scene: scenes/clutter_blocks_a.yaml
  voice: precise
  tags: [ordinal, perspective, number_word]
  holding: null
  context: []
  text: take the fifth block from your left in the row nearest to me
  expect: {understood: true, command: pick_up, object: b15}
- id: c1-019
  scene: scenes/clutter_blocks_a.yaml
  voice: careless
  tags: [ordinal, unattributed_perspective, number_2nd]
  holding: null
  context: []
  text: 2nd red block from the left
  expect: {understood: true, command: pick_up, object: b08}
- id: c1-022
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [negation_select, superlative]
  holding: null
  context: []
  text: I want the yellow block near me, the one that isn't touching a green block
  expect: {understood: true, command: pick_up, object: b14}
- id: c1-026
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [placement, region, perspective]
  holding: b03
  context: []
  text: put it down next to the red block in the corner on your right
  expect: {understood: true, command: place, object: b03, reference: b05, relation: next_to}
- id: c1-030
  scene: scenes/clutter_blocks_a.yaml
  voice: precise
  tags: [superlative, perspective, group]
  holding: null
  context: []
  text: the leftmost block in the row closest to you, from your point of view
  expect: {understood: true, command: pick_up, object: b01}
- id: c1-035
  scene: scenes/clutter_blocks_a.yaml
  voice: polite
  tags: [want, region, perspective]
  holding: null
  context: []
  text: I'd like the red block at the back on your left, thanks
  expect: {understood: true, command: pick_up, object: b01}
- id: c1-036
  scene: scenes/clutter_blocks_a.yaml
  voice: careless
  tags: [typo, superlative, perspective]
  holding: null
  context: []
  text: grab teh rightmost bleu block from my side
  expect: {understood: true, command: pick_up, object: b11}
- id: c1-037
  scene: scenes/clutter_blocks_a.yaml
  voice: careless
  tags: [typo, abbreviation, superlative, anchor_object, touching]
  holding: null
  context: []
  text: can u grab the gren block closest to the yelow one in the middle row
  expect: {understood: true, command: pick_up, object: b06}
- id: c1-038
  scene: scenes/clutter_blocks_a.yaml
  voice: polite
  tags: [polite, question_request, superlative, anchor_speaker]
  holding: null
  context: []
  text: Would you mind handing me the yellow block that's nearest to me? Thanks so much.
  expect: {understood: true, command: pick_up, object: b14}
- id: c1-039
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [long, setup_sentence, between, group, perspective]
  holding: null
  context: []
  text: Okay, so this might be a bit confusing. If you look at the table there are three rows of blocks, and the one furthest from me, closest to you, has five blocks in it. I'm interested in the yellow one in that row, the one between the blue block and the red block on my left side. Could you please pick that one up and hold it for a moment?
  expect: {understood: true, command: pick_up, object: b04}
- id: c1-040
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [map_words, perspective]
  holding: null
  context: []
  text: the red block at the top right
  expect: {understood: true, command: pick_up, object: b01}
- id: c1-041
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [question_request, region, anchor_robot]
  holding: null
  context: []
  text: hey robot, do you see the green block on the far side of the table from you, near the middle? can you pick that up?
  expect: {understood: true, command: pick_up, object: b13}
- id: c1-042
  scene: scenes/clutter_blocks_a.yaml
  voice: careless
  tags: [typo, abbreviation, number_3rd, ordinal, perspective]
  holding: null
  context: []
  text: pick up the 3rd blok from ur right in the row closest 2 me
  expect: {understood: true, command: pick_up, object: b13}
- id: c1-043
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [conversation, placement, next_to]
  holding: b03
  context: [pick up the blue block closest to you]
  text: and put it next to the yellow block in the front row
  expect: {understood: true, command: place, object: b03, reference: b14, relation: next_to}
- id: c1-044
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [question_request, touching]
  holding: null
  context: []
  text: which block is touching the green one? grab that
  expect: {understood: true, command: pick_up, object: b07}
- id: c1-045
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [negation_select, ambiguous, perspective]
  holding: null
  context: []
  text: pick up a red block, but not the one nearest to me and not the one on your far left
  expect: {ambiguous: true}
- id: c5-001
  scene: scenes/clutter_groups.yaml
  voice: terse
  tags: [group]
  holding: null
  context: []
  text: the lone green block
  expect: {understood: true, command: pick_up, object: g05}
- id: c5-002
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [group, relative_clause]
  holding: null
  context: []
  text: pick up the green block that's off by itself
  expect: {understood: true, command: pick_up, object: g05}
- id: c5-003
  scene: scenes/clutter_groups.yaml
  voice: precise
  tags: [group, superlative, perspective]
  holding: null
  context: []
  text: In the cluster of greens, take the one at the corner nearest me and on my left.
  expect: {understood: true, command: pick_up, object: g02}
- id: c5-004
  scene: scenes/clutter_groups.yaml
  voice: precise
  tags: [group, superlative, perspective]
  holding: null
  context: []
  text: Of the four green blocks bunched together, pick up the one farthest from me on my right.
  expect: {understood: true, command: pick_up, object: g03}
- id: c5-006
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [group, negation_select]
  holding: null
  context: []
  text: the yellow block that isn't part of the pair
  expect: {understood: true, command: pick_up, object: g08}
- id: c5-009
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [surrounded_by, negation_select]
  holding: null
  context: []
  text: the blue block that's not surrounded by reds
  expect: {understood: true, command: pick_up, object: g14}
- id: c5-010
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [group, only]
  holding: null
  context: []
  text: grab the only orange block
  expect: {understood: true, command: pick_up, object: g16}
- id: c5-012
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [under]
  holding: null
  context: []
  text: pick up the book under the orange block
  expect: {understood: true, command: pick_up, object: g15}
- id: c5-013
  scene: scenes/clutter_groups.yaml
  voice: terse
  tags: [ambiguous]
  holding: null
  context: []
  text: orange thing
  expect: {ambiguous: true}
- id: c5-017
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [superlative, anchor_speaker]
  holding: null
  context: []
  text: the red block closest to me
  expect: {understood: true, command: pick_up, object: g18}
- id: c5-019
  scene: scenes/clutter_groups.yaml
  voice: precise
  tags: [left_of, perspective, relative_clause]
  holding: null
  context: []
  text: pick up the red block to the left of the blue one that's surrounded, from your point of view
  expect: {understood: true, command: pick_up, object: g10}
- id: c5-020
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [in_front_of, perspective]
  holding: null
  context: []
  text: the red block in front of the blue one in the middle, from your side
  expect: {understood: true, command: pick_up, object: g12}
- id: c5-021
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [behind, perspective]
  holding: null
  context: []
  text: grab the red block behind the blue one in the middle, from where I am
  expect: {understood: true, command: pick_up, object: g12}
- id: c5-023
  scene: scenes/clutter_groups.yaml
  voice: precise
  tags: [group, superlative, perspective]
  holding: null
  context: []
  text: from the cluster, pick up the block in the corner closest to you, on your left
  expect: {understood: true, command: pick_up, object: g03}
- id: c5-024
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [superlative, anchor_group, far_from]
  holding: null
  context: []
  text: the green block farthest from the cluster
  expect: {understood: true, command: pick_up, object: g05}
- id: c5-025
  scene: scenes/clutter_groups.yaml
  voice: terse
  tags: [placement, 'on']
  holding: g16
  context: []
  text: put it back on the book
  expect: {understood: true, command: place, object: g16, reference: g15, relation: 'on'}
- id: c5-032
  scene: scenes/clutter_groups.yaml
  voice: terse
  tags: [release]
  holding: g16
  context: []
  text: drop it
  expect: {understood: true, command: release}
- id: c5-033
  scene: scenes/clutter_groups.yaml
  voice: chatty
  tags: [conversation, correction, group]
  holding: null
  context: [pick up the lone yellow block]
  text: no no, one of the two yellow ones that are together, the one on your right
  expect: {understood: true, command: pick_up, object: g06}
- id: c5-038
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [touching, group, perspective]
  holding: null
  context: []
  text: pick up the yellow block touching the other yellow one, the one on my right
  expect: {understood: true, command: pick_up, object: g07}
- id: c5-039
  scene: scenes/clutter_groups.yaml
  voice: terse
  tags: [map_words]
  holding: null
  context: []
  text: red block at the bottom
  expect: {understood: true, command: pick_up, object: g18}
- id: c2-002
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [next_to]
  holding: null
  context: []
  text: pick up the red block next to the cup
  expect: {understood: true, command: pick_up, object: k03}
- id: c2-005
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [next_to]
  holding: null
  context: []
  text: grab the green block next to the bowl
  expect: {understood: true, command: pick_up, object: k12}
- id: c2-006
  scene: scenes/clutter_landmarks.yaml
  voice: chatty
  tags: [next_to, perspective, region]
  holding: null
  context: []
  text: the green one right by the plate, on my side
  expect: {understood: true, command: pick_up, object: k11}
- id: c2-008
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [negation_select, ambiguous]
  holding: null
  context: []
  text: pick up a blue block, not the one on the plate and not the one by the bowl
  expect: {ambiguous: true}
- id: c2-009
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [negation_select, near]
  holding: null
  context: []
  text: the green block that isn't near the bowl or the plate
  expect: {understood: true, command: pick_up, object: k09}
- id: c2-010
  scene: scenes/clutter_landmarks.yaml
  voice: precise
  tags: [between]
  holding: null
  context: []
  text: Pick up the red block between the plate and the cup.
  expect: {understood: true, command: pick_up, object: k02}
- id: c2-011
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [superlative, anchor_object, far_from]
  holding: null
  context: []
  text: get the red block farthest from the plate
  expect: {understood: true, command: pick_up, object: k03}
- id: c2-013
  scene: scenes/clutter_landmarks.yaml
  voice: terse
  tags: [placement, 'on']
  holding: k04
  context: []
  text: put it on the plate
  expect: {understood: true, command: place, object: k04, reference: plate, relation: 'on'}
- id: c2-017
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [negation_task, placement]
  holding: k02
  context: []
  text: don't put it on the plate
  expect:
    understood: true
    object: k02
    negated: true
    avoid: [plate]
- id: c2-019
  scene: scenes/clutter_landmarks.yaml
  voice: terse
  tags: [get_me]
  holding: null
  context: []
  text: bring me the cup
  expect: {understood: true, command: pick_up, object: cup}
- id: c2-021
  scene: scenes/clutter_landmarks.yaml
  voice: precise
  tags: [ordinal, perspective]
  holding: null
  context: []
  text: the third red block from my left
  expect: {understood: true, command: pick_up, object: k02}
- id: c2-023
  scene: scenes/clutter_landmarks.yaml
  voice: terse
  tags: [superlative, anchor_speaker]
  holding: null
  context: []
  text: green block closest to me
  expect: {understood: true, command: pick_up, object: k11}
- id: c2-024
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [superlative, anchor_speaker, far_from]
  holding: null
  context: []
  text: pick up the green block that's farthest away from me
  expect: {understood: true, command: pick_up, object: k09}
- id: c2-027
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [right_of, perspective]
  holding: null
  context: []
  text: pick up the blue block just to the right of the plate, from your side
  expect: {understood: true, command: pick_up, object: k05}
- id: c2-028
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [nonsense]
  holding: null
  context: []
  text: flibber the wobbly sprocket
  expect: {understood: false}
- id: c2-032
  scene: scenes/clutter_landmarks.yaml
  voice: terse
  tags: [move, perspective]
  holding: k07
  context: []
  text: a bit to my left
  expect: {understood: true, command: move, direction: right}
- id: c2-035
  scene: scenes/clutter_landmarks.yaml
  voice: polite
  tags: [polite, relative_clause, beside]
  holding: null
  context: []
  text: if it's not too much trouble, could you pick up the red block that's sitting right beside the cup
  expect: {understood: true, command: pick_up, object: k03}
- id: c2-036
  scene: scenes/clutter_landmarks.yaml
  voice: careless
  tags: [no_apostrophe, question_request, on_top]
  holding: null
  context: []
  text: whats on the plate? pick it up
  expect: {understood: true, command: pick_up, object: k07}
- id: c2-037
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [want, region, perspective]
  holding: null
  context: []
  text: I want the red block on my side of the table
  expect: {understood: true, command: pick_up, object: k04}
- id: c2-039
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [get_me, reduced_relative, left_of, perspective]
  holding: null
  context: []
  text: hand me the block sitting left of the bowl, from your side
  expect: {understood: true, command: pick_up, object: k04}
- id: c3-002
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [ambiguous]
  holding: null
  context: []
  text: pick up the red one
  expect: {ambiguous: true}
- id: c3-003
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [next_to]
  holding: null
  context: []
  text: grab the blue block next to the red bowl
  expect: {understood: true, command: pick_up, object: m10}
- id: c3-004
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [absent_relation, in]
  holding: null
  context: []
  text: pick up the block in the bowl
  expect: {understood: false}
- id: c3-006
  scene: scenes/clutter_mixed.yaml
  voice: terse
  tags: [perspective]
  holding: null
  context: []
  text: can on my left
  expect: {understood: true, command: pick_up, object: m06}
- id: c3-010
  scene: scenes/clutter_mixed.yaml
  voice: terse
  tags: [middle]
  holding: null
  context: []
  text: middle cup
  expect: {understood: true, command: pick_up, object: m02}
- id: c3-012
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [superlative, anchor_object]
  holding: null
  context: []
  text: get the blue thing closest to the plate
  expect: {understood: true, command: pick_up, object: m05}
- id: c3-014
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [placement, in]
  holding: m10
  context: []
  text: put it in the red bowl
  expect: {understood: true, command: place, object: m10, reference: m07, relation: in}
- id: c3-016
  scene: scenes/clutter_mixed.yaml
  voice: chatty
  tags: [placement, speed, orientation, two_clause]
  holding: m02
  context: []
  text: carry it over to the plate slowly, and keep it upright the whole way
  expect: {understood: true, object: m02, reference: m12, speed: slow, orientation: upright}
- id: c3-017
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [superlative, anchor_robot, far_from]
  holding: null
  context: []
  text: pick up the blue block farthest from you
  expect: {understood: true, command: pick_up, object: m13}
- id: c3-018
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [region, perspective]
  holding: null
  context: []
  text: the red block on my side of the table
  expect: {understood: true, command: pick_up, object: m11}
- id: c3-019
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [region, perspective]
  holding: null
  context: []
  text: take the white block near the edge on your left
  expect: {understood: true, command: pick_up, object: m09}
- id: c3-020
  scene: scenes/clutter_mixed.yaml
  voice: precise
  tags: [between]
  holding: null
  context: []
  text: Pick up the cup between the red cup and the blue cup.
  expect: {understood: true, command: pick_up, object: m02}
- id: c3-023
  scene: scenes/clutter_mixed.yaml
  voice: chatty
  tags: [filler, clause_order]
  holding: null
  context: []
  text: um yeah, so the blue cup, could you grab that
  expect: {understood: true, command: pick_up, object: m03}
- id: c3-024
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [superlative, anchor_object]
  holding: null
  context: []
  text: pick up the object closest to the plate
  expect: {understood: true, command: pick_up, object: m05}
- id: c3-025
  scene: scenes/clutter_mixed.yaml
  voice: precise
  tags: [behind, perspective]
  holding: null
  context: []
  text: pick up the block just behind the red bowl, from where I stand
  expect: {understood: true, command: pick_up, object: m10}
- id: c3-026
  scene: scenes/clutter_mixed.yaml
  voice: terse
  tags: [colour_and_category]
  holding: null
  context: []
  text: red bowl
  expect: {understood: true, command: pick_up, object: m07}
- id: c3-028
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [absent_object]
  holding: null
  context: []
  text: grab the bottle
  expect: {understood: false}
- id: c3-030
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [two_clause, placement]
  holding: null
  context: []
  text: get the blue cup and put it on the plate
  expect: {understood: true, object: m03, reference: m12, relation: 'on'}
- id: c3-032
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: the cup on your right
  expect: {understood: true, command: pick_up, object: m03}
- id: c3-033
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: the cup on my right
  expect: {understood: true, command: pick_up, object: m01}
- id: c3-039
  scene: scenes/clutter_mixed.yaml
  voice: polite
  tags: [polite, question_request, superlative, anchor_object]
  holding: null
  context: []
  text: Could you hand me the cup that's closest to the red can, please?
  expect: {understood: true, command: pick_up, object: m01}
- id: c4-002
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [ordinal, perspective, group]
  holding: null
  context: []
  text: the fifth block from your left in the row closest to me
  expect: {understood: true, command: pick_up, object: r05}
- id: c4-003
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [ordinal, perspective, group]
  holding: null
  context: []
  text: Take the fifth block from my left in the row closest to me.
  expect: {understood: true, command: pick_up, object: r03}
- id: c4-004
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [ordinal, perspective, group]
  holding: null
  context: []
  text: second red block from your right in the row nearest you
  expect: {understood: true, command: pick_up, object: r11}
- id: c4-005
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [ordinal, perspective, group]
  holding: null
  context: []
  text: the second red block from my right in the row nearest you
  expect: {understood: true, command: pick_up, object: r09}
- id: c4-008
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [between, ambiguous]
  holding: null
  context: []
  text: grab the green block between two red ones in the row by you
  expect: {ambiguous: true}
- id: c4-011
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [region, perspective]
  holding: null
  context: []
  text: the red block in the corner on my right
  expect: {understood: true, command: pick_up, object: r08}
- id: c4-013
  scene: scenes/clutter_rows.yaml
  voice: careless
  tags: [ordinal, number_4th, unattributed_perspective]
  holding: null
  context: []
  text: 4th green from the left
  expect: {understood: true, command: pick_up, object: r04}
- id: c4-017
  scene: scenes/clutter_rows.yaml
  voice: chatty
  tags: [filler, perspective, clause_order]
  holding: null
  context: []
  text: so like, the yellow one over on my right side, can you grab it
  expect: {understood: true, command: pick_up, object: r14}
- id: c4-018
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [superlative, perspective, group]
  holding: null
  context: []
  text: the rightmost green block in the row nearest you, from my perspective
  expect: {understood: true, command: pick_up, object: r10}
- id: c4-019
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [placement, next_to, region]
  holding: r14
  context: []
  text: put it next to the green block at my right end of the row nearest me
  expect: {understood: true, command: place, object: r14, reference: r01, relation: next_to}
- id: c4-020
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the orange block
  expect: {understood: false}
- id: c4-022
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [negation_select, perspective]
  holding: null
  context: []
  text: the yellow block that isn't on my left
  expect: {understood: true, command: pick_up, object: r14}
- id: c4-023
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [in_front_of, perspective, nested]
  holding: null
  context: []
  text: the block directly in front of the yellow one on my left, from my side
  expect: {understood: true, command: pick_up, object: r06}
- id: c4-026
  scene: scenes/clutter_rows.yaml
  voice: careless
  tags: [typo, ordinal, perspective, number_word]
  holding: null
  context: []
  text: pick the secnd green one from ur left in the row closest to me
  expect: {understood: true, command: pick_up, object: r03}
- id: c4-028
  scene: scenes/clutter_rows.yaml
  voice: chatty
  tags: [conversation, correction, ordinal]
  holding: null
  context: [pick up the third green block from my right in the row closest to me]
  text: no wait, the fourth one
  expect: {understood: true, command: pick_up, object: r06}
- id: c4-029
  scene: scenes/clutter_rows.yaml
  voice: chatty
  tags: [conversation, next_to]
  holding: null
  context: [pick up the yellow block on your left]
  text: hmm, actually the red block next to it in the row nearest you
  expect: {understood: true, command: pick_up, object: r09}
- id: c4-030
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [superlative, group, ordinal, perspective]
  holding: null
  context: []
  text: the last green block on your right in the row nearest me
  expect: {understood: true, command: pick_up, object: r07}
- id: c4-033
  scene: scenes/clutter_rows.yaml
  voice: careless
  tags: [typo, number_2nd, ordinal, perspective]
  holding: null
  context: []
  text: pick up the 2nd yelow block from my left
  expect: {understood: true, command: pick_up, object: r14}
- id: c4-037
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [map_words, perspective]
  holding: null
  context: []
  text: the red block at the top right
  expect: {understood: true, command: pick_up, object: r08}
- id: c6-002
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [size, superlative]
  holding: null
  context: []
  text: the smallest blue block please
  expect: {understood: true, command: pick_up, object: z01}
- id: c6-005
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [size]
  holding: null
  context: []
  text: grab the big red block
  expect: {understood: true, command: pick_up, object: z05}
- id: c6-008
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [size]
  holding: null
  context: []
  text: pick up the small box
  expect: {understood: true, command: pick_up, object: z06}
- id: c6-012
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [placement, superlative, anchor_robot]
  holding: z02
  context: []
  text: put it on the plate closest to you
  expect: {understood: true, command: place, object: z02, reference: z09, relation: 'on'}
- id: c6-016
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [size, negation_select, ambiguous]
  holding: null
  context: []
  text: the blue block that is not the biggest or the smallest
  expect: {ambiguous: true}
- id: c6-017
  scene: scenes/clutter_sizes.yaml
  voice: precise
  tags: [size, superlative, anchor_robot]
  holding: null
  context: []
  text: Pick up the medium-sized blue block closest to you.
  expect: {understood: true, command: pick_up, object: z02}
- id: c6-018
  scene: scenes/clutter_sizes.yaml
  voice: terse
  tags: [colour_and_category]
  holding: null
  context: []
  text: blue book
  expect: {understood: true, command: pick_up, object: z12}
- id: c6-019
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [region]
  holding: null
  context: []
  text: the blue block in the middle of the table
  expect: {understood: true, command: pick_up, object: z11}
- id: c6-022
  scene: scenes/clutter_sizes.yaml
  voice: careless
  tags: [typo, size]
  holding: null
  context: []
  text: grab the biggist blue blok
  expect: {understood: true, command: pick_up, object: z03}
- id: c6-023
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: the box on my left
  expect: {understood: true, command: pick_up, object: z07}
- id: c6-024
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [move, distance, number_word]
  holding: z03
  context: []
  text: move it back ten centimetres
  expect: {understood: true, command: move, direction: back, distance_m: 0.1}
- id: c6-025
  scene: scenes/clutter_sizes.yaml
  voice: chatty
  tags: [move, anchor_speaker]
  holding: z03
  context: []
  text: bring it towards me a little
  expect: {understood: true, command: move, direction: forward}
- id: c6-029
  scene: scenes/clutter_sizes.yaml
  voice: polite
  tags: [move, distance, number_word, polite]
  holding: z03
  context: []
  text: please lower it five centimetres
  expect: {understood: true, command: move, direction: down, distance_m: 0.05}
- id: c6-031
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [superlative, anchor_object, size]
  holding: null
  context: []
  text: take the block closest to the big box
  expect: {understood: true, command: pick_up, object: z11}
- id: c6-033
  scene: scenes/clutter_sizes.yaml
  voice: chatty
  tags: [setup_sentence, size]
  holding: null
  context: []
  text: There are three red blocks and they're all different sizes. I need the one in the middle, size-wise.
  expect: {understood: true, command: pick_up, object: z10}
- id: c6-034
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [absent_object]
  holding: null
  context: []
  text: hand me the scissors
  expect: {understood: false}
- id: c6-035
  scene: scenes/clutter_sizes.yaml
  voice: careless
  tags: [typo, size, superlative]
  holding: null
  context: []
  text: pik up the tiniest blu block
  expect: {understood: true, command: pick_up, object: z01}
- id: c6-036
  scene: scenes/clutter_sizes.yaml
  voice: polite
  tags: [polite, question_request, placement, size]
  holding: null
  context: []
  text: Could you please put the small red block on top of the tall box?
  expect: {understood: true, object: z04, reference: z08, relation: 'on'}
- id: c6-038
  scene: scenes/clutter_sizes.yaml
  voice: terse
  tags: [get_me, size, superlative]
  holding: null
  context: []
  text: get me the largest red one
  expect: {understood: true, command: pick_up, object: z05}
- id: rg-002
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: precise
  tags: [ordinal, perspective]
  holding: null
  context: []
  text: pick up the third green block from your left
  expect: {understood: true, command: pick_up, object: green_3}
- id: rg-003
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: plain
  tags: [superlative, perspective]
  holding: null
  context: []
  text: the green one furthest to my left
  expect: {understood: true, command: pick_up, object: green_4}
- id: rg-007
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: terse
  tags: [only]
  holding: null
  context: []
  text: the yellow one
  expect: {understood: true, command: pick_up, object: yellow_1}
- id: rg-008
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: precise
  tags: [between]
  holding: null
  context: []
  text: Pick up the block between the two blue blocks.
  expect: {understood: true, command: pick_up, object: yellow_1}
- id: rg-009
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: plain
  tags: [next_to, relative_clause]
  holding: null
  context: []
  text: the green block that's next to the orange one
  expect: {understood: true, command: pick_up, object: green_3}
- id: rg-010
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: careless
  tags: [ordinal, unattributed_perspective]
  holding: null
  context: []
  text: second green from the right
  expect: {understood: true, command: pick_up, object: green_2}
- id: rl-004
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: plain
  tags: [placement, 'on']
  holding: cube
  context: []
  text: put it down on the laptop
  expect: {understood: true, command: place, object: cube, reference: laptop, relation: 'on'}
- id: rl-006
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: plain
  tags: [move, perspective]
  holding: cube
  context: []
  text: move it a little to my right
  expect: {understood: true, command: move, direction: left}
- id: rl-008
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: polite
  tags: [stop, question_request]
  holding: cube
  context: []
  text: could you stop for a second
  expect: {understood: true, command: stop}
- id: rl-009
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: plain
  tags: [orientation]
  holding: cube
  context: []
  text: hold it sideways
  expect: {understood: true, orientation: sideways}
- id: rl-010
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: plain
  tags: [away_from]
  holding: cube
  context: []
  text: keep the cube away from the laptop
  expect:
    understood: true
    avoid: [laptop]
- id: ru-001
  scene: ../../scenarios/put_cup_upright.yaml
  voice: precise
  tags: [placement, orientation]
  holding: cup
  context: []
  text: Set the cup down on the green plate, keeping it upright the whole time.
  expect: {understood: true, command: place, object: cup, reference: plate, relation: 'on', orientation: upright}
- id: ru-002
  scene: ../../scenarios/put_cup_upright.yaml
  voice: chatty
  tags: [orientation, setup_sentence]
  holding: cup
  context: []
  text: Careful, it's full. Keep it upright.
  expect: {understood: true, command: keep, orientation: upright}
- id: ru-004
  scene: ../../scenarios/put_cup_upright.yaml
  voice: careless
  tags: [orientation, no_apostrophe, negation_paraphrase]
  holding: cup
  context: []
  text: dont tip it over
  expect: {understood: true, orientation: upright}
- id: ru-008
  scene: ../../scenarios/put_cup_upright.yaml
  voice: polite
  tags: [speed, polite]
  holding: cup
  context: []
  text: faster please
  expect: {understood: true, speed: fast}
- id: ru-009
  scene: ../../scenarios/put_cup_upright.yaml
  voice: plain
  tags: [absent_colour]
  holding: cup
  context: []
  text: put it on the red plate
  expect: {understood: false}
- id: sb-001
  scene: scenes/simple_books.yaml
  voice: terse
  tags: [plain]
  holding: null
  context: []
  text: yellow block
  expect: {understood: true, command: pick_up, object: yellow_block}
- id: sb-005
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: grab the block on your right
  expect: {understood: true, command: pick_up, object: yellow_block}
- id: sb-008
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [placement, between]
  holding: orange_block
  context: []
  text: put it between the laptop and the book
  expect: {understood: true, command: place, object: orange_block, relation: between}
- id: sb-009
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [colour_and_category]
  holding: null
  context: []
  text: pick up the silver laptop
  expect: {understood: true, command: pick_up, object: laptop}
- id: sb-010
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the gold laptop
  expect: {understood: false}
- id: sb-011
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [speed]
  holding: null
  context: []
  text: grab the mug slowly
  expect: {understood: true, command: pick_up, object: mug, speed: slow}
- id: sb-013
  scene: scenes/simple_books.yaml
  voice: terse
  tags: [colour_only]
  holding: null
  context: []
  text: the red thing
  expect: {understood: true, command: pick_up, object: book}
- id: sb-014
  scene: scenes/simple_books.yaml
  voice: chatty
  tags: [long, setup_sentence, placement, next_to, perspective]
  holding: null
  context: []
  text: So I'm working on my laptop and there's this little orange block right next to it that keeps getting in my way. Could you pick that up and put it over on the book, on my left? Thanks a lot.
  expect: {understood: true, object: orange_block, reference: book, relation: 'on'}
- id: sb-020
  scene: scenes/simple_books.yaml
  voice: chatty
  tags: [conversation, correction, next_to]
  holding: null
  context: [pick up the block next to the book]
  text: oh wait, I meant the one by the laptop
  expect: {understood: true, command: pick_up, object: orange_block}
- id: sb-021
  scene: scenes/simple_books.yaml
  voice: chatty
  tags: [question_request, reduced_relative, right_of, perspective]
  holding: null
  context: []
  text: hmm, can you pick up the thing that's sitting right of the laptop, from your side?
  expect: {understood: true, command: pick_up, object: mug}
- id: sx-001
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [ambiguous]
  holding: null
  context: []
  text: pick up the blue block
  expect: {ambiguous: true}
- id: sx-002
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [superlative, anchor_robot]
  holding: null
  context: []
  text: the blue block closest to you
  expect: {understood: true, command: pick_up, object: block_a}
- id: sx-005
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [superlative, anchor_object, placement, in]
  holding: null
  context: []
  text: put the blue block nearest the bottle in the box
  expect: {understood: true, object: block_a, reference: box, relation: in}
- id: sx-007
  scene: scenes/simple_box.yaml
  voice: terse
  tags: [placement, drop, in]
  holding: block_b
  context: []
  text: drop it in the box
  expect: {understood: true, command: place, object: block_b, reference: box, relation: in}
- id: sx-008
  scene: scenes/simple_box.yaml
  voice: terse
  tags: [plain]
  holding: null
  context: []
  text: bottle please
  expect: {understood: true, command: pick_up, object: bottle}
- id: sx-009
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [orientation]
  holding: bottle
  context: []
  text: keep it upright
  expect: {understood: true, command: keep, orientation: upright}
- id: sx-010
  scene: scenes/simple_box.yaml
  voice: precise
  tags: [ordinal, perspective]
  holding: null
  context: []
  text: the second blue block from my left
  expect: {understood: true, command: pick_up, object: block_a}
- id: sx-013
  scene: scenes/simple_box.yaml
  voice: precise
  tags: [placement, distance, behind, perspective]
  holding: block_a
  context: []
  text: put it down 5 cm behind the box, from my side
  expect: {understood: true, command: place, object: block_a, reference: box, relation: behind, perspective: speaker, distance_m: 0.05}
- id: sx-014
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the red block
  expect: {understood: false}
- id: sx-015
  scene: scenes/simple_box.yaml
  voice: chatty
  tags: [one_of]
  holding: null
  context: []
  text: whatever, just grab a blue block
  expect: {understood: true, ambiguous: false, command: pick_up}
- id: sx-019
  scene: scenes/simple_box.yaml
  voice: chatty
  tags: [conversation, correction]
  holding: null
  context: [pick up the blue block closest to you]
  text: nope, not that one
  expect: {understood: true, command: pick_up, object: block_b}
- id: su-001
  scene: scenes/simple_cups.yaml
  voice: terse
  tags: [ambiguous]
  holding: null
  context: []
  text: grab the cup
  expect: {ambiguous: true}
- id: su-005
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [placement, speed]
  holding: red_cup
  context: []
  text: put it on the yellow plate very slowly
  expect: {understood: true, command: place, object: red_cup, reference: plate, relation: 'on', speed: slow}
- id: su-006
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [placement, next_to]
  holding: white_cup
  context: []
  text: put it next to the can
  expect: {understood: true, command: place, object: white_cup, reference: can, relation: next_to}
- id: su-007
  scene: scenes/simple_cups.yaml
  voice: terse
  tags: [negation_task, near]
  holding: white_cup
  context: []
  text: not near the red cup
  expect:
    understood: true
    negated: true
    avoid: [red_cup]
- id: su-014
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [orientation]
  holding: white_cup
  context: []
  text: hold it upside down
  expect: {understood: true, orientation: upside_down}
- id: su-015
  scene: scenes/simple_cups.yaml
  voice: chatty
  tags: [conversation, correction]
  holding: null
  context: [pick up the red cup]
  text: no, the other one
  expect: {understood: true, command: pick_up, object: white_cup}
- id: su-017
  scene: scenes/simple_cups.yaml
  voice: polite
  tags: [polite, question_request, between]
  holding: null
  context: []
  text: can you please pass me the can between the two cups
  expect: {understood: true, command: pick_up, object: can}
- id: su-019
  scene: scenes/simple_cups.yaml
  voice: chatty
  tags: [filler, speed]
  holding: red_cup
  context: []
  text: uh, maybe go a little faster
  expect: {understood: true, speed: fast}
- id: su-020
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: the cup on your left
  expect: {understood: true, command: pick_up, object: red_cup}
- id: su-021
  scene: scenes/simple_cups.yaml
  voice: careless
  tags: [abbreviation, get_me]
  holding: null
  context: []
  text: i need u to bring me the red cup
  expect: {understood: true, command: pick_up, object: red_cup}
- id: su-022
  scene: scenes/simple_cups.yaml
  voice: terse
  tags: [stop, synonym]
  holding: red_cup
  context: []
  text: freeze!
  expect: {understood: true, command: stop}
- id: sd-001
  scene: scenes/simple_desk.yaml
  voice: chatty
  tags: [filler, polite]
  holding: null
  context: []
  text: okay so um, could you grab the red block for me?
  expect: {understood: true, command: pick_up, object: red_block}
- id: sd-003
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [negation_task]
  holding: cup
  context: []
  text: don't put it on the laptop
  expect:
    understood: true
    object: cup
    negated: true
    avoid: [laptop]
- id: sd-007
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [next_to, perspective]
  holding: null
  context: []
  text: the thing next to the laptop, on your left
  expect: {understood: true, command: pick_up, object: can}
- id: sd-008
  scene: scenes/simple_desk.yaml
  voice: terse
  tags: [plain]
  holding: null
  context: []
  text: laptop
  expect: {understood: true, command: pick_up, object: laptop}
- id: sd-012
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: grab the yellow cup
  expect: {understood: false}
- id: sd-014
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [placement, speed, clause_order]
  holding: red_block
  context: []
  text: slowly put it on the book
  expect: {understood: true, command: place, object: red_block, reference: book, relation: 'on', speed: slow}
- id: sd-016
  scene: scenes/simple_desk.yaml
  voice: terse
  tags: [conversation, put_down]
  holding: cup
  context: [pick up the cup]
  text: now put it down
  expect: {understood: true, object: cup}
- id: sd-017
  scene: scenes/simple_desk.yaml
  voice: terse
  tags: [release]
  holding: cup
  context: []
  text: let go
  expect: {understood: true, command: release}
- id: sd-020
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [negation_select, perspective]
  holding: null
  context: []
  text: grab the thing on my right that isn't the laptop
  expect: {understood: true, command: pick_up, object: can}
- id: sd-021
  scene: scenes/simple_desk.yaml
  voice: terse
  tags: [orientation, synonym]
  holding: cup
  context: []
  text: keep it level
  expect: {understood: true, command: keep, orientation: upright}
- id: sd-022
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [orientation]
  holding: cup
  context: []
  text: turn it upside down
  expect: {understood: true, orientation: upside_down}
- id: sd-023
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [superlative, anchor_speaker]
  holding: null
  context: []
  text: pick up the object closest to me
  expect: {understood: true, command: pick_up, object: book}
- id: sk-002
  scene: scenes/simple_kitchen.yaml
  voice: polite
  tags: [ambiguous, question_request]
  holding: null
  context: []
  text: could you hand me the green thing
  expect: {ambiguous: true}
- id: sk-003
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: the green one on your right
  expect: {understood: true, command: pick_up, object: bottle}
- id: sk-005
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [placement, 'on']
  holding: green_block
  context: []
  text: put it on the plate
  expect: {understood: true, command: place, object: green_block, reference: plate, relation: 'on'}
- id: sk-006
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [orientation, placement, two_clause]
  holding: mug
  context: []
  text: keep it upright and put it on the plate
  expect: {understood: true, object: mug, reference: plate, relation: 'on', orientation: upright}
- id: sk-010
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [synonym]
  holding: null
  context: []
  text: pick up the cup
  expect: {understood: true, command: pick_up, object: mug}
- id: sk-011
  scene: scenes/simple_kitchen.yaml
  voice: careless
  tags: [typo]
  holding: null
  context: []
  text: pik up teh bowl
  expect: {understood: true, command: pick_up, object: bowl}
- id: sk-012
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [move, distance, number_word]
  holding: mug
  context: []
  text: move it up ten centimetres
  expect: {understood: true, command: move, direction: up, distance_m: 0.1}
- id: sk-015
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: grab the bowl on my right
  expect: {understood: true, command: pick_up, object: bowl}
- id: sk-017
  scene: scenes/simple_kitchen.yaml
  voice: chatty
  tags: [stop, two_clause]
  holding: bottle
  context: []
  text: stop, there's someone there
  expect: {understood: true, command: stop}
- id: sk-021
  scene: scenes/simple_kitchen.yaml
  voice: polite
  tags: [polite, placement]
  holding: mug
  context: []
  text: would you mind putting the mug in the bowl?
  expect: {understood: true, command: place, object: mug, reference: bowl, relation: in}
- id: sk-022
  scene: scenes/simple_kitchen.yaml
  voice: chatty
  tags: [long, setup_sentence, placement, orientation, speed]
  holding: null
  context: []
  text: I'm about to make some tea, so could you grab the red mug for me, and when you've got it, set it down on the plate nice and slow, keeping it upright? Thanks.
  expect: {understood: true, object: mug, reference: plate, relation: 'on', orientation: upright}
- id: st-001
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: pick up the block on my left
  expect: {understood: true, command: pick_up, object: green_block}
- id: st-002
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: pick up the block on your left
  expect: {understood: true, command: pick_up, object: red_block}
- id: st-003
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [unattributed_perspective]
  holding: null
  context: []
  text: pick up the block on the left
  expect: {understood: true, command: pick_up, object: green_block}
- id: st-004
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [placement, 'on']
  holding: null
  context: []
  text: put the red block on the box
  expect: {understood: true, object: red_block, reference: box, relation: 'on'}
- id: st-005
  scene: scenes/simple_two_blocks.yaml
  voice: precise
  tags: [placement, distance, perspective]
  holding: red_block
  context: []
  text: put it 20 cm to the right of the box, from my view
  expect: {understood: true, command: place, object: red_block, reference: box, relation: right_of, perspective: speaker, distance_m: 0.2}
- id: st-009
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [move, distance, anchor_robot]
  holding: red_block
  context: []
  text: move it away from you 5 cm
  expect: {understood: true, command: move, direction: forward, distance_m: 0.05}
- id: st-010
  scene: scenes/simple_two_blocks.yaml
  voice: terse
  tags: [move, distance]
  holding: red_block
  context: []
  text: go down 3 cm
  expect: {understood: true, command: move, direction: down, distance_m: 0.03}
- id: st-016
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the blue block
  expect: {understood: false}
- id: st-018
  scene: scenes/simple_two_blocks.yaml
  voice: precise
  tags: [placement, left_of, perspective]
  holding: red_block
  context: []
  text: place it to the left of the green block, from your side
  expect: {understood: true, command: place, object: red_block, reference: green_block, relation: left_of, perspective: robot}
- id: st-020
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [conversation, negation_task]
  holding: green_block
  context: [put the green block on the box]
  text: wait, don't put it there
  expect:
    understood: true
    negated: true
    avoid: [box]
- id: st-021
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [move, distance, imperial, number_word]
  holding: green_block
  context: []
  text: move it up two inches
  expect: {understood: true, command: move, direction: up, distance_m: 0.0508}
- id: st-023
  scene: scenes/simple_two_blocks.yaml
  voice: careless
  tags: [no_apostrophe, placement, in]
  holding: null
  context: []
  text: lets put the red block in the box
  expect: {understood: true, object: red_block, reference: box, relation: in}
