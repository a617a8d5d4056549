# The dev half of the human-style language evaluation set (README.md). Written by split.py;
# never edit, move or re-split items (README.md says which fixes are allowed and lists them).
items:
- id: c1-001
  scene: scenes/clutter_blocks_a.yaml
  voice: terse
  tags: [superlative, perspective]
  holding: null
  context: []
  text: red block furthest to my left
  expect: {understood: true, command: pick_up, object: b05}
- id: c1-003
  scene: scenes/clutter_blocks_a.yaml
  voice: precise
  tags: [ordinal, perspective]
  holding: null
  context: []
  text: Pick up the second green block from my left.
  expect: {understood: true, command: pick_up, object: b13}
- id: c1-004
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [superlative, anchor_robot]
  holding: null
  context: []
  text: pick up the yellow block closest to you
  expect: {understood: true, command: pick_up, object: b04}
- id: c1-005
  scene: scenes/clutter_blocks_a.yaml
  voice: careless
  tags: [typo, touching, relative_clause]
  holding: null
  context: []
  text: pik up the yelow block thats touching a green one
  expect: {understood: true, command: pick_up, object: b07}
- id: c1-006
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [touching]
  holding: null
  context: []
  text: grab the green block touching the yellow one
  expect: {understood: true, command: pick_up, object: b06}
- id: c1-007
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [setup_sentence, region, superlative]
  holding: null
  context: []
  text: There are four blue blocks on the table. Take the one nearest the middle of the table.
  expect: {understood: true, command: pick_up, object: b03}
- id: c1-008
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [region]
  holding: null
  context: []
  text: the red block in the middle of the table please
  expect: {understood: true, command: pick_up, object: b08}
- id: c1-009
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [get_me, region, perspective]
  holding: null
  context: []
  text: hand me the blue one in the corner on my right
  expect: {understood: true, command: pick_up, object: b11}
- id: c1-012
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [absent_object, get_me]
  holding: null
  context: []
  text: can you get me the banana?
  expect: {understood: false}
- id: c1-014
  scene: scenes/clutter_blocks_a.yaml
  voice: terse
  tags: [map_words]
  holding: null
  context: []
  text: top green block
  expect: {understood: true, command: pick_up, object: b02}
- id: c1-020
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [superlative, anchor_object, nested]
  holding: null
  context: []
  text: get the green one closest to the blue block in the row nearest you
  expect: {understood: true, command: pick_up, object: b02}
- id: c1-021
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [next_to, nested, relative_clause]
  holding: null
  context: []
  text: pick up the red block that's next to the yellow block closest to you
  expect: {understood: true, command: pick_up, object: b08}
- id: c1-023
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [conversation, correction]
  holding: null
  context: [grab the blue block in the front row on my left]
  text: no sorry, the other one
  expect: {understood: true, command: pick_up, object: b11}
- id: c1-024
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [conversation, correction, next_to]
  holding: null
  context: [pick up the green block closest to you]
  text: actually no, the yellow one next to it
  expect: {understood: true, command: pick_up, object: b07}
- id: c1-025
  scene: scenes/clutter_blocks_a.yaml
  voice: terse
  tags: [stop]
  holding: null
  context: [pick up the green block closest to me]
  text: stop!
  expect: {understood: true, command: stop}
- id: c1-027
  scene: scenes/clutter_blocks_a.yaml
  voice: chatty
  tags: [long, setup_sentence, group]
  holding: null
  context: []
  text: Okay, so there are a bunch of blocks on the table in like three rows. In the row closest to me there's a blue one at each end. I want you to pick up the one at my left end, please, and be careful because there's a lot of stuff around it.
  expect: {understood: true, command: pick_up, object: b15}
- id: c1-028
  scene: scenes/clutter_blocks_a.yaml
  voice: polite
  tags: [question_request, superlative, anchor_robot]
  holding: null
  context: []
  text: could you pass me the green block that is furthest from you
  expect: {understood: true, command: pick_up, object: b13}
- id: c1-029
  scene: scenes/clutter_blocks_a.yaml
  voice: terse
  tags: [superlative, anchor_speaker]
  holding: null
  context: []
  text: closest block to me
  expect: {understood: true, command: pick_up, object: b14}
- id: c1-031
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [ambiguous, size]
  holding: null
  context: []
  text: pick up the biggest red block
  expect: {ambiguous: true}
- id: c1-032
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [superlative, anchor_object]
  holding: null
  context: []
  text: the red block closest to the green block in the front row
  expect: {understood: true, command: pick_up, object: b08}
- id: c1-033
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: pick up the green block on your right
  expect: {understood: true, command: pick_up, object: b09}
- id: c1-034
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [ambiguous, perspective]
  holding: null
  context: []
  text: pick up the green block on my right
  expect: {ambiguous: true}
- id: c1-046
  scene: scenes/clutter_blocks_a.yaml
  voice: plain
  tags: [middle, group]
  holding: null
  context: []
  text: the middle block of the row nearest you
  expect: {understood: true, command: pick_up, object: b03}
- id: c5-005
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [group, perspective]
  holding: null
  context: []
  text: from the pair of yellows, the one on my left
  expect: {understood: true, command: pick_up, object: g06}
- id: c5-007
  scene: scenes/clutter_groups.yaml
  voice: terse
  tags: [group]
  holding: null
  context: []
  text: lone yellow block
  expect: {understood: true, command: pick_up, object: g08}
- id: c5-008
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [surrounded_by]
  holding: null
  context: []
  text: pick up the blue block surrounded by red blocks
  expect: {understood: true, command: pick_up, object: g09}
- id: c5-011
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [on_top]
  holding: null
  context: []
  text: take the block on top of the book
  expect: {understood: true, command: pick_up, object: g16}
- id: c5-014
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [colour_and_category]
  holding: null
  context: []
  text: grab the orange cup
  expect: {understood: true, command: pick_up, object: g17}
- id: c5-015
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [next_to]
  holding: null
  context: []
  text: the red block next to the orange cup
  expect: {understood: true, command: pick_up, object: g12}
- id: c5-016
  scene: scenes/clutter_groups.yaml
  voice: precise
  tags: [between, anchor_speaker]
  holding: null
  context: []
  text: Pick up the red block between the surrounded blue block and me.
  expect: {understood: true, command: pick_up, object: g13}
- id: c5-018
  scene: scenes/clutter_groups.yaml
  voice: precise
  tags: [left_of, perspective, surrounded_by]
  holding: null
  context: []
  text: the red block to the left of the surrounded blue block, from my point of view
  expect: {understood: true, command: pick_up, object: g11}
- id: c5-022
  scene: scenes/clutter_groups.yaml
  voice: chatty
  tags: [group, one_of]
  holding: null
  context: []
  text: just grab one of the yellow ones in the pair, whichever
  expect: {understood: true, ambiguous: false, command: pick_up}
- id: c5-026
  scene: scenes/clutter_groups.yaml
  voice: careless
  tags: [placement, next_to, group]
  holding: g14
  context: []
  text: drop it nxt to the lone yellow block
  expect: {understood: true, command: place, object: g14, reference: g08, relation: next_to}
- id: c5-027
  scene: scenes/clutter_groups.yaml
  voice: chatty
  tags: [long, group, negation_select, region, perspective]
  holding: null
  context: []
  text: okay, so you see the little square of four green blocks on your left? Not those. I want the green one that's off by itself over on your right, near the edge.
  expect: {understood: true, command: pick_up, object: g05}
- id: c5-028
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [negation_select, next_to]
  holding: null
  context: []
  text: grab the red block that's not next to the blue one
  expect: {understood: true, command: pick_up, object: g18}
- id: c5-029
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [near, group]
  holding: null
  context: []
  text: the blue block near the cluster of greens
  expect: {understood: true, command: pick_up, object: g14}
- id: c5-030
  scene: scenes/clutter_groups.yaml
  voice: precise
  tags: [ordinal, perspective]
  holding: null
  context: []
  text: the second yellow block from your left
  expect: {understood: true, command: pick_up, object: g06}
- id: c5-031
  scene: scenes/clutter_groups.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the purple cup
  expect: {understood: false}
- id: c5-034
  scene: scenes/clutter_groups.yaml
  voice: careless
  tags: [typo, surrounded_by]
  holding: null
  context: []
  text: the blue one surounded by red ones
  expect: {understood: true, command: pick_up, object: g09}
- id: c5-035
  scene: scenes/clutter_groups.yaml
  voice: careless
  tags: [typo, on_top]
  holding: null
  context: []
  text: grab the orng block on top of the book
  expect: {understood: true, command: pick_up, object: g16}
- id: c5-036
  scene: scenes/clutter_groups.yaml
  voice: polite
  tags: [polite, question_request, group]
  holding: null
  context: []
  text: Can you hand me the yellow block that's on its own, please?
  expect: {understood: true, command: pick_up, object: g08}
- id: c5-037
  scene: scenes/clutter_groups.yaml
  voice: chatty
  tags: [filler, surrounded_by, clause_order]
  holding: null
  context: []
  text: ok so um, the blue one in the middle of all those red ones, yeah, grab that
  expect: {understood: true, command: pick_up, object: g09}
- id: c5-040
  scene: scenes/clutter_groups.yaml
  voice: precise
  tags: [map_words, group, perspective]
  holding: null
  context: []
  text: the green block at the top left of the cluster
  expect: {understood: true, command: pick_up, object: g01}
- id: c2-001
  scene: scenes/clutter_landmarks.yaml
  voice: chatty
  tags: [filler, polite, on_top, relative_clause]
  holding: null
  context: []
  text: okay so um, could you grab the blue block that's on the plate for me?
  expect: {understood: true, command: pick_up, object: k07}
- id: c2-003
  scene: scenes/clutter_landmarks.yaml
  voice: precise
  tags: [relative_clause, beside]
  holding: null
  context: []
  text: Pick up the block which is beside the cup.
  expect: {understood: true, command: pick_up, object: k03}
- id: c2-004
  scene: scenes/clutter_landmarks.yaml
  voice: terse
  tags: [next_to]
  holding: null
  context: []
  text: blue block next to the bowl
  expect: {understood: true, command: pick_up, object: k08}
- id: c2-007
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [beside, perspective]
  holding: null
  context: []
  text: take the green block beside the plate on your left
  expect: {understood: true, command: pick_up, object: k10}
- id: c2-012
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [superlative, anchor_object]
  holding: null
  context: []
  text: the blue block closest to the cup
  expect: {understood: true, command: pick_up, object: k06}
- id: c2-014
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [placement, in]
  holding: k04
  context: []
  text: set it down in the bowl
  expect: {understood: true, command: place, object: k04, reference: bowl, relation: in}
- id: c2-015
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [placement, distance, number_word, unattributed_perspective]
  holding: k06
  context: []
  text: put it down ten centimetres to the left of the bowl
  expect: {understood: true, command: place, object: k06, reference: bowl, relation: left_of, distance_m: 0.1}
- id: c2-016
  scene: scenes/clutter_landmarks.yaml
  voice: precise
  tags: [placement, distance, perspective]
  holding: k06
  context: []
  text: Place it about 10 cm to the left of the cup, my left.
  expect: {understood: true, command: place, object: k06, reference: cup, relation: left_of, perspective: speaker, distance_m: 0.1}
- id: c2-018
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [conversation, placement, in]
  holding: k03
  context: [pick up the red block by the cup]
  text: and now put it in the bowl
  expect: {understood: true, command: place, object: k03, reference: bowl, relation: in}
- id: c2-020
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [colour_and_category]
  holding: null
  context: []
  text: pick up the gray bowl
  expect: {understood: true, command: pick_up, object: bowl}
- id: c2-022
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [on_top]
  holding: null
  context: []
  text: take the block on top of the plate
  expect: {understood: true, command: pick_up, object: k07}
- id: c2-025
  scene: scenes/clutter_landmarks.yaml
  voice: careless
  tags: [typo, next_to]
  holding: null
  context: []
  text: grab the blu block by the bowl
  expect: {understood: true, command: pick_up, object: k08}
- id: c2-026
  scene: scenes/clutter_landmarks.yaml
  voice: precise
  tags: [behind, perspective]
  holding: null
  context: []
  text: pick up the red block behind the cup, from where I'm standing
  expect: {understood: true, command: pick_up, object: k03}
- id: c2-029
  scene: scenes/clutter_landmarks.yaml
  voice: chatty
  tags: [long, setup_sentence, placement, on_top]
  holding: null
  context: []
  text: Hey, so I'm setting the table and there's a blue block sitting right on the plate, which is kind of annoying. Could you take that block off the plate and put it in the bowl for me? Thanks.
  expect: {understood: true, object: k07, reference: bowl, relation: in}
- id: c2-030
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [placement, next_to]
  holding: null
  context: []
  text: put the red block next to the cup on the plate
  expect: {understood: true, object: k03, reference: plate, relation: 'on'}
- id: c2-031
  scene: scenes/clutter_landmarks.yaml
  voice: precise
  tags: [move, distance]
  holding: k07
  context: []
  text: move it up 5 cm
  expect: {understood: true, command: move, object: k07, direction: up, distance_m: 0.05}
- id: c2-033
  scene: scenes/clutter_landmarks.yaml
  voice: terse
  tags: [release]
  holding: k07
  context: []
  text: release it
  expect: {understood: true, command: release}
- id: c2-034
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the yellow block next to the plate
  expect: {understood: false}
- id: c2-038
  scene: scenes/clutter_landmarks.yaml
  voice: chatty
  tags: [long, setup_sentence, filler, placement, next_to]
  holding: null
  context: []
  text: so um, there's a cup over on your right side and right next to it there's a red block, I think. Could you, uh, grab that red block and put it on the plate? And don't knock the cup over please.
  expect: {understood: true, object: k03, reference: plate, relation: 'on'}
- id: c2-040
  scene: scenes/clutter_landmarks.yaml
  voice: plain
  tags: [reduced_relative, right_of, perspective]
  holding: null
  context: []
  text: grab the block sitting to the right of the bowl from where I'm standing
  expect: {understood: true, command: pick_up, object: k04}
- id: c3-001
  scene: scenes/clutter_mixed.yaml
  voice: terse
  tags: [colour_and_category]
  holding: null
  context: []
  text: the red cup
  expect: {understood: true, command: pick_up, object: m01}
- id: c3-005
  scene: scenes/clutter_mixed.yaml
  voice: polite
  tags: [question_request, superlative, anchor_robot]
  holding: null
  context: []
  text: can you hand me the can closest to you?
  expect: {understood: true, command: pick_up, object: m05}
- id: c3-007
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [ambiguous, next_to]
  holding: null
  context: []
  text: pick up the white block next to the can
  expect: {ambiguous: true}
- id: c3-008
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [next_to, colour_and_category]
  holding: null
  context: []
  text: pick up the white block next to the red can
  expect: {understood: true, command: pick_up, object: m09}
- id: c3-009
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [next_to]
  holding: null
  context: []
  text: the white block beside the white can
  expect: {understood: true, command: pick_up, object: m14}
- id: c3-011
  scene: scenes/clutter_mixed.yaml
  voice: precise
  tags: [superlative, perspective]
  holding: null
  context: []
  text: Pick up the leftmost cup from your point of view.
  expect: {understood: true, command: pick_up, object: m01}
- id: c3-013
  scene: scenes/clutter_mixed.yaml
  voice: terse
  tags: [placement, 'on']
  holding: m08
  context: []
  text: on the plate
  expect: {understood: true, command: place, object: m08, reference: m12, relation: 'on'}
- id: c3-015
  scene: scenes/clutter_mixed.yaml
  voice: terse
  tags: [orientation]
  holding: m02
  context: []
  text: keep it upright
  expect: {understood: true, command: keep, object: m02, orientation: upright}
- id: c3-021
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [negation_select]
  holding: null
  context: []
  text: grab the cup that's not red or blue
  expect: {understood: true, command: pick_up, object: m02}
- id: c3-022
  scene: scenes/clutter_mixed.yaml
  voice: careless
  tags: [abbreviation, polite]
  holding: null
  context: []
  text: can u get me the blue can pls
  expect: {understood: true, command: pick_up, object: m05}
- id: c3-027
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the green cup
  expect: {understood: false}
- id: c3-029
  scene: scenes/clutter_mixed.yaml
  voice: chatty
  tags: [conversation, correction]
  holding: null
  context: [pick up the white block next to the red can]
  text: sorry, I meant the one next to the white can
  expect: {understood: true, command: pick_up, object: m14}
- id: c3-031
  scene: scenes/clutter_mixed.yaml
  voice: polite
  tags: [polite, placement, next_to]
  holding: null
  context: []
  text: could you please move the red can next to the plate
  expect: {understood: true, object: m04, reference: m12, relation: next_to}
- id: c3-034
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [negation_task]
  holding: m03
  context: []
  text: don't put it near the red bowl
  expect:
    understood: true
    object: m03
    negated: true
    avoid: [m07]
- id: c3-035
  scene: scenes/clutter_mixed.yaml
  voice: polite
  tags: [polite]
  holding: null
  context: []
  text: if it's not too much trouble, could you pick up the white cup
  expect: {understood: true, command: pick_up, object: m02}
- id: c3-036
  scene: scenes/clutter_mixed.yaml
  voice: careless
  tags: [typo]
  holding: null
  context: []
  text: grab the bleu cup
  expect: {understood: true, command: pick_up, object: m03}
- id: c3-037
  scene: scenes/clutter_mixed.yaml
  voice: chatty
  tags: [setup_sentence, get_me, perspective]
  holding: null
  context: []
  text: Okay so there's a bunch of cups and cans here. I need the white can, it's on my left I think, could you bring it to me?
  expect: {understood: true, command: pick_up, object: m06}
- id: c3-038
  scene: scenes/clutter_mixed.yaml
  voice: precise
  tags: [behind, perspective, relative_clause]
  holding: null
  context: []
  text: pick up the can that is behind the plate from my point of view
  expect: {understood: true, command: pick_up, object: m05}
- id: c3-040
  scene: scenes/clutter_mixed.yaml
  voice: plain
  tags: [get_me, far_from, anchor_speaker]
  holding: null
  context: []
  text: hand me the red block that's far from me
  expect: {understood: true, command: pick_up, object: m08}
- id: c3-041
  scene: scenes/clutter_mixed.yaml
  voice: careless
  tags: [orientation, no_apostrophe, negation_paraphrase]
  holding: m01
  context: []
  text: dont let it tip
  expect: {understood: true, orientation: upright}
- id: c4-001
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [ordinal, perspective, group]
  holding: null
  context: []
  text: pick up the third green block from my right in the row closest to me
  expect: {understood: true, command: pick_up, object: r04}
- id: c4-006
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: pick up the yellow block on my left
  expect: {understood: true, command: pick_up, object: r15}
- id: c4-007
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: pick up the yellow block on your left
  expect: {understood: true, command: pick_up, object: r14}
- id: c4-009
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [middle, group]
  holding: null
  context: []
  text: the block in the middle of the row nearest me
  expect: {understood: true, command: pick_up, object: r04}
- id: c4-010
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [region, group, perspective]
  holding: null
  context: []
  text: pick up the block at the end of the row closest to you, on my left
  expect: {understood: true, command: pick_up, object: r13}
- id: c4-012
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [superlative, anchor_object, nested]
  holding: null
  context: []
  text: get the green block closest to the yellow block on my right
  expect: {understood: true, command: pick_up, object: r03}
- id: c4-014
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [superlative, anchor_speaker]
  holding: null
  context: []
  text: pick up the red block closest to me
  expect: {understood: true, command: pick_up, object: r05}
- id: c4-015
  scene: scenes/clutter_rows.yaml
  voice: terse
  tags: [terse, group, perspective]
  holding: null
  context: []
  text: green, my left end, row closest to me
  expect: {understood: true, command: pick_up, object: r07}
- id: c4-016
  scene: scenes/clutter_rows.yaml
  voice: chatty
  tags: [setup_sentence, ordinal, group]
  holding: null
  context: []
  text: There are two rows of blocks. In the one closer to you, count the red ones from my left. Pick up the third.
  expect: {understood: true, command: pick_up, object: r09}
- id: c4-021
  scene: scenes/clutter_rows.yaml
  voice: terse
  tags: [ambiguous]
  holding: null
  context: []
  text: grab the green block
  expect: {ambiguous: true}
- id: c4-024
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [behind, perspective, nested]
  holding: null
  context: []
  text: pick up the block behind the yellow one on my right, from your point of view
  expect: {understood: true, command: pick_up, object: r02}
- id: c4-025
  scene: scenes/clutter_rows.yaml
  voice: precise
  tags: [in_front_of, perspective, nested]
  holding: null
  context: []
  text: pick up the block in front of the yellow one on my right, from your point of view
  expect: {understood: true, command: pick_up, object: r09}
- id: c4-027
  scene: scenes/clutter_rows.yaml
  voice: polite
  tags: [polite, ordinal, number_word, perspective]
  holding: null
  context: []
  text: Would you mind picking up the first red block on my left in the row nearest you?
  expect: {understood: true, command: pick_up, object: r13}
- id: c4-031
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [move, perspective, distance]
  holding: r10
  context: []
  text: move it 10 cm to your left
  expect: {understood: true, command: move, direction: left, distance_m: 0.1}
- id: c4-032
  scene: scenes/clutter_rows.yaml
  voice: plain
  tags: [move, perspective, distance, number_word]
  holding: r10
  context: []
  text: now move it twenty centimeters to my left
  expect: {understood: true, command: move, direction: right, distance_m: 0.2}
- id: c4-034
  scene: scenes/clutter_rows.yaml
  voice: chatty
  tags: [long, setup_sentence, ordinal, group, speed]
  holding: null
  context: []
  text: 'Right, so in front of you there are two long rows of blocks with a couple of yellow ones in between. Look at the row that''s farther from you, the one right in front of me. Starting from my left end, count the green blocks: one, two, three. I want the third green one. Please pick it up slowly, there isn''t much room.'
  expect: {understood: true, command: pick_up, object: r04, speed: slow}
- id: c4-035
  scene: scenes/clutter_rows.yaml
  voice: polite
  tags: [polite, between, group, perspective]
  holding: null
  context: []
  text: Would you mind grabbing the red block right between the two green ones at my right end of the row nearest me?
  expect: {understood: true, command: pick_up, object: r02}
- id: c4-036
  scene: scenes/clutter_rows.yaml
  voice: terse
  tags: [map_words, ambiguous]
  holding: null
  context: []
  text: the top yellow block
  expect: {ambiguous: true}
- id: c4-038
  scene: scenes/clutter_rows.yaml
  voice: terse
  tags: [map_words, perspective]
  holding: null
  context: []
  text: bottom left block
  expect: {understood: true, command: pick_up, object: r07}
- id: c6-001
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [size, superlative]
  holding: null
  context: []
  text: pick up the biggest blue block
  expect: {understood: true, command: pick_up, object: z03}
- id: c6-003
  scene: scenes/clutter_sizes.yaml
  voice: terse
  tags: [size]
  holding: null
  context: []
  text: tiny blue one
  expect: {understood: true, command: pick_up, object: z01}
- id: c6-004
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [size]
  holding: null
  context: []
  text: grab the small red block
  expect: {understood: true, command: pick_up, object: z04}
- id: c6-006
  scene: scenes/clutter_sizes.yaml
  voice: terse
  tags: [size]
  holding: null
  context: []
  text: the tall box
  expect: {understood: true, command: pick_up, object: z08}
- id: c6-007
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [size]
  holding: null
  context: []
  text: pick up the big box
  expect: {understood: true, command: pick_up, object: z07}
- id: c6-009
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [on_top, size]
  holding: null
  context: []
  text: the red block on top of the small box
  expect: {understood: true, command: pick_up, object: z10}
- id: c6-010
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [under]
  holding: null
  context: []
  text: grab the box under the red block
  expect: {understood: true, command: pick_up, object: z06}
- id: c6-011
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [placement, 'on', size]
  holding: z02
  context: []
  text: put it on the big box
  expect: {understood: true, command: place, object: z02, reference: z07, relation: 'on'}
- id: c6-013
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [placement, perspective]
  holding: z02
  context: []
  text: put it on the plate on my right
  expect: {understood: true, command: place, object: z02, reference: z13, relation: 'on'}
- id: c6-014
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [next_to]
  holding: null
  context: []
  text: the red block next to the white plate on your right
  expect: {understood: true, command: pick_up, object: z05}
- id: c6-015
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [near, size]
  holding: null
  context: []
  text: pick up the red block near the tall box
  expect: {understood: true, command: pick_up, object: z04}
- id: c6-020
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [size, ordinal, ambiguous]
  holding: null
  context: []
  text: the second biggest blue block
  expect: {ambiguous: true}
- id: c6-021
  scene: scenes/clutter_sizes.yaml
  voice: precise
  tags: [size, ordinal]
  holding: null
  context: []
  text: pick up the second smallest red block
  expect: {understood: true, command: pick_up, object: z10}
- id: c6-026
  scene: scenes/clutter_sizes.yaml
  voice: terse
  tags: [move]
  holding: z03
  context: []
  text: higher
  expect: {understood: true, command: move, direction: up}
- id: c6-027
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the green block
  expect: {understood: false}
- id: c6-028
  scene: scenes/clutter_sizes.yaml
  voice: terse
  tags: [stop]
  holding: null
  context: []
  text: stop stop stop
  expect: {understood: true, command: stop}
- id: c6-030
  scene: scenes/clutter_sizes.yaml
  voice: plain
  tags: [next_to, size, nested]
  holding: null
  context: []
  text: get me the blue block next to the big blue one
  expect: {understood: true, command: pick_up, object: z11}
- id: c6-032
  scene: scenes/clutter_sizes.yaml
  voice: terse
  tags: [negation_task]
  holding: z04
  context: []
  text: not on the book
  expect:
    understood: true
    object: z04
    negated: true
    avoid: [z12]
- id: c6-037
  scene: scenes/clutter_sizes.yaml
  voice: chatty
  tags: [question_request, setup_sentence, next_to, perspective]
  holding: null
  context: []
  text: hmm, you know the big box over there? I want the blue book right next to it, on my left
  expect: {understood: true, command: pick_up, object: z12}
- id: rg-001
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: precise
  tags: [ordinal, perspective]
  holding: null
  context: []
  text: the second green block from my right
  expect: {understood: true, command: pick_up, object: green_2}
- id: rg-004
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: plain
  tags: [superlative, anchor_robot]
  holding: null
  context: []
  text: grab the orange block closest to you
  expect: {understood: true, command: pick_up, object: orange_2}
- id: rg-005
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: plain
  tags: [next_to]
  holding: null
  context: []
  text: the orange block next to a green one
  expect: {understood: true, command: pick_up, object: orange_2}
- id: rg-006
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: pick up the blue block on my right
  expect: {understood: true, command: pick_up, object: blue_1}
- id: rg-011
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: precise
  tags: [ordinal, impossible]
  holding: null
  context: []
  text: pick up the fifth green block from my left
  expect: {understood: false}
- id: rg-012
  scene: ../../scenarios/pick_second_green_from_your_right.yaml
  voice: chatty
  tags: [only, filler, clause_order]
  holding: null
  context: []
  text: the red block, yeah that one, could you grab it
  expect: {understood: true, command: pick_up, object: red_1}
- id: rl-001
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: plain
  tags: [placement, 'on']
  holding: cube
  context: []
  text: set the cube down on the table please
  expect: {understood: true, command: place, object: cube, reference: table, relation: 'on'}
- id: rl-002
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: plain
  tags: [conversation, negation_task, deixis]
  holding: cube
  context: [put the cube on the table]
  text: no no, not there
  expect: {understood: true, negated: true}
- id: rl-003
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: careless
  tags: [negation_task, no_apostrophe]
  holding: cube
  context: []
  text: dont put it on the laptop
  expect:
    understood: true
    object: cube
    negated: true
    avoid: [laptop]
- id: rl-005
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: plain
  tags: [placement, next_to, speed]
  holding: cube
  context: []
  text: put it next to the laptop, slowly
  expect: {understood: true, command: place, object: cube, reference: laptop, relation: next_to, speed: slow}
- id: rl-007
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: precise
  tags: [placement, distance, in_front_of, perspective]
  holding: cube
  context: []
  text: put it 10cm in front of the laptop from your point of view
  expect: {understood: true, command: place, object: cube, reference: laptop, relation: in_front_of, perspective: robot, distance_m: 0.1}
- id: ru-003
  scene: ../../scenarios/put_cup_upright.yaml
  voice: terse
  tags: [placement, 'on']
  holding: cup
  context: []
  text: on the plate
  expect: {understood: true, command: place, object: cup, reference: plate, relation: 'on'}
- id: ru-005
  scene: ../../scenarios/put_cup_upright.yaml
  voice: precise
  tags: [placement, perspective, left_of]
  holding: cup
  context: []
  text: put it down just to the left of the plate, on my left
  expect: {understood: true, command: place, object: cup, reference: plate, relation: left_of, perspective: speaker}
- id: ru-006
  scene: ../../scenarios/put_cup_upright.yaml
  voice: terse
  tags: [move]
  holding: cup
  context: []
  text: up a bit
  expect: {understood: true, command: move, direction: up}
- id: ru-007
  scene: ../../scenarios/put_cup_upright.yaml
  voice: terse
  tags: [speed]
  holding: cup
  context: []
  text: slowly
  expect: {understood: true, speed: slow}
- id: ru-010
  scene: ../../scenarios/put_cup_upright.yaml
  voice: chatty
  tags: [long, placement, orientation, speed]
  holding: cup
  context: []
  text: okay so this one is a bit delicate, the cup has water in it, so I need you to carry it over to the green plate nice and slowly and set it down there without tilting it, if you can
  expect: {understood: true, object: cup, reference: plate, relation: 'on', speed: slow}
- id: rl-011
  scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
  voice: chatty
  tags: [stop, synonym]
  holding: cube
  context: []
  text: whoa whoa, hold on
  expect: {understood: true, command: stop}
- id: sb-002
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [next_to]
  holding: null
  context: []
  text: pick up the block next to the laptop
  expect: {understood: true, command: pick_up, object: orange_block}
- id: sb-003
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [next_to]
  holding: null
  context: []
  text: pick up the block next to the book
  expect: {understood: true, command: pick_up, object: yellow_block}
- id: sb-004
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: grab the block on my right
  expect: {understood: true, command: pick_up, object: orange_block}
- id: sb-006
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [negation_task, placement, two_clause]
  holding: mug
  context: []
  text: don't put it on the laptop, put it on the book
  expect:
    understood: true
    object: mug
    reference: book
    relation: 'on'
    avoid: [laptop]
- id: sb-007
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [placement, 'on']
  holding: mug
  context: []
  text: put it on the laptop
  expect: {understood: true, command: place, object: mug, reference: laptop, relation: 'on'}
- id: sb-012
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [placement, on_top]
  holding: yellow_block
  context: []
  text: put it on top of the book
  expect: {understood: true, command: place, object: yellow_block, reference: book, relation: 'on'}
- id: sb-015
  scene: scenes/simple_books.yaml
  voice: careless
  tags: [typo, abbreviation, get_me]
  holding: null
  context: []
  text: bring me teh mug plz
  expect: {understood: true, command: pick_up, object: mug}
- id: sb-016
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [orientation]
  holding: mug
  context: []
  text: rotate it upside down
  expect: {understood: true, orientation: upside_down}
- id: sb-017
  scene: scenes/simple_books.yaml
  voice: precise
  tags: [placement, right_of, perspective]
  holding: mug
  context: []
  text: place it to the right of the book, your right
  expect: {understood: true, command: place, object: mug, reference: book, relation: right_of, perspective: robot}
- id: sb-018
  scene: scenes/simple_books.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the green block
  expect: {understood: false}
- id: sb-019
  scene: scenes/simple_books.yaml
  voice: terse
  tags: [ambiguous]
  holding: null
  context: []
  text: pick up the block
  expect: {ambiguous: true}
- id: sx-003
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [superlative, anchor_speaker]
  holding: null
  context: []
  text: the blue block closest to me
  expect: {understood: true, command: pick_up, object: block_b}
- id: sx-004
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [perspective, region]
  holding: null
  context: []
  text: the blue block on my far left
  expect: {understood: true, command: pick_up, object: block_b}
- id: sx-006
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [placement, in]
  holding: block_b
  context: []
  text: put it in the bowl
  expect: {understood: true, command: place, object: block_b, reference: bowl, relation: in}
- id: sx-011
  scene: scenes/simple_box.yaml
  voice: terse
  tags: [plain]
  holding: null
  context: []
  text: grab the box
  expect: {understood: true, command: pick_up, object: box}
- id: sx-012
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [colour_and_category]
  holding: null
  context: []
  text: the white bowl
  expect: {understood: true, command: pick_up, object: bowl}
- id: sx-016
  scene: scenes/simple_box.yaml
  voice: terse
  tags: [region, anchor_robot]
  holding: null
  context: []
  text: block, your side
  expect: {understood: true, command: pick_up, object: block_a}
- id: sx-017
  scene: scenes/simple_box.yaml
  voice: careless
  tags: [abbreviation, placement, 'on']
  holding: null
  context: []
  text: uh, could ya put the bowl on the box
  expect: {understood: true, object: bowl, reference: box, relation: 'on'}
- id: sx-018
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [nonsense]
  holding: null
  context: []
  text: the the the of and
  expect: {understood: false}
- id: sx-020
  scene: scenes/simple_box.yaml
  voice: plain
  tags: [superlative, anchor_object, far_from]
  holding: null
  context: []
  text: pick up the blue block farthest from the bowl
  expect: {understood: true, command: pick_up, object: block_b}
- id: sx-021
  scene: scenes/simple_box.yaml
  voice: polite
  tags: [polite, placement, in]
  holding: null
  context: []
  text: would you be so kind as to put the bottle in the box
  expect: {understood: true, object: bottle, reference: box, relation: in}
- id: su-002
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [perspective]
  holding: null
  context: []
  text: the cup on my left
  expect: {understood: true, command: pick_up, object: white_cup}
- id: su-003
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [superlative, anchor_object]
  holding: null
  context: []
  text: pick up the cup nearest the plate
  expect: {understood: true, command: pick_up, object: white_cup}
- id: su-004
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [placement, orientation, two_clause]
  holding: red_cup
  context: []
  text: put it on the plate and keep it upright
  expect: {understood: true, object: red_cup, reference: plate, relation: 'on', orientation: upright}
- id: su-008
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [superlative, anchor_robot, far_from]
  holding: null
  context: []
  text: pick up the cup that's farther from you
  expect: {understood: true, command: pick_up, object: red_cup}
- id: su-009
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [superlative, anchor_speaker]
  holding: null
  context: []
  text: pick up the cup closest to me
  expect: {understood: true, command: pick_up, object: red_cup}
- id: su-010
  scene: scenes/simple_cups.yaml
  voice: terse
  tags: [get_me]
  holding: null
  context: []
  text: hand me the blue can
  expect: {understood: true, command: pick_up, object: can}
- id: su-011
  scene: scenes/simple_cups.yaml
  voice: careless
  tags: [typo]
  holding: null
  context: []
  text: pik up the whit cup
  expect: {understood: true, command: pick_up, object: white_cup}
- id: su-012
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the green cup
  expect: {understood: false}
- id: su-013
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [orientation]
  holding: red_cup
  context: []
  text: tilt it sideways
  expect: {understood: true, orientation: sideways}
- id: su-016
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [conversation, placement]
  holding: white_cup
  context: [pick up the white cup]
  text: and put it on the plate
  expect: {understood: true, command: place, object: white_cup, reference: plate, relation: 'on'}
- id: su-018
  scene: scenes/simple_cups.yaml
  voice: plain
  tags: [move, toward, distance, number_word]
  holding: white_cup
  context: []
  text: move it fifteen centimetres towards the plate
  expect: {understood: true, command: move, reference: plate, relation: toward, distance_m: 0.15}
- id: sd-002
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [two_clause, placement, 'on']
  holding: null
  context: []
  text: pick up the cup and put it on the book
  expect: {understood: true, object: cup, reference: book, relation: 'on'}
- id: sd-004
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [placement, next_to]
  holding: red_block
  context: []
  text: put it next to the can
  expect: {understood: true, command: place, object: red_block, reference: can, relation: next_to}
- id: sd-005
  scene: scenes/simple_desk.yaml
  voice: polite
  tags: [question_request, get_me]
  holding: null
  context: []
  text: can you hand me the can?
  expect: {understood: true, command: pick_up, object: can}
- id: sd-006
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [want]
  holding: null
  context: []
  text: I want the cup
  expect: {understood: true, command: pick_up, object: cup}
- id: sd-009
  scene: scenes/simple_desk.yaml
  voice: precise
  tags: [placement, distance, perspective, number_word]
  holding: cup
  context: []
  text: Set it down ten centimetres to the left of the book. My left.
  expect: {understood: true, command: place, object: cup, reference: book, relation: left_of, perspective: speaker, distance_m: 0.1}
- id: sd-010
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [placement, in_front_of, unattributed_perspective]
  holding: cup
  context: []
  text: put it in front of the laptop
  expect: {understood: true, command: place, object: cup, reference: laptop, relation: in_front_of}
- id: sd-011
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [absent_object]
  holding: null
  context: []
  text: pick up the banana
  expect: {understood: false}
- id: sd-013
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [category_only]
  holding: null
  context: []
  text: pick up the block
  expect: {understood: true, command: pick_up, object: red_block}
- id: sd-015
  scene: scenes/simple_desk.yaml
  voice: plain
  tags: [move, perspective]
  holding: red_block
  context: []
  text: move it a bit to your left
  expect: {understood: true, command: move, direction: left}
- id: sd-018
  scene: scenes/simple_desk.yaml
  voice: chatty
  tags: [long, setup_sentence, placement, negation_task]
  holding: null
  context: []
  text: Alright, here's what I need. There's a white cup on your right, kind of near the middle, and a blue book closer to me. I'd like you to pick up the cup, carry it over slowly, and set it down on the book, but please don't go anywhere near the laptop while you're doing it.
  expect: {understood: true, object: cup, reference: book, relation: 'on'}
- id: sd-019
  scene: scenes/simple_desk.yaml
  voice: careless
  tags: [polite, no_apostrophe, abbreviation, placement]
  holding: null
  context: []
  text: if its not too much trouble could u put the red block on the book
  expect: {understood: true, object: red_block, reference: book, relation: 'on'}
- id: sd-024
  scene: scenes/simple_desk.yaml
  voice: careless
  tags: [filler, slang]
  holding: null
  context: []
  text: yo grab the can real quick
  expect: {understood: true, command: pick_up, object: can}
- id: sd-025
  scene: scenes/simple_desk.yaml
  voice: polite
  tags: [polite, question_request]
  holding: null
  context: []
  text: Sorry to bother you, but could you pass me the book?
  expect: {understood: true, command: pick_up, object: book}
- id: sk-001
  scene: scenes/simple_kitchen.yaml
  voice: terse
  tags: [get_me]
  holding: null
  context: []
  text: bring me the mug
  expect: {understood: true, command: pick_up, object: mug}
- id: sk-004
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [placement, in]
  holding: green_block
  context: []
  text: put it in the bowl
  expect: {understood: true, command: place, object: green_block, reference: bowl, relation: in}
- id: sk-007
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [speed, near]
  holding: bottle
  context: []
  text: go slowly near the person
  expect: {understood: true, speed: slow}
- id: sk-008
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [away_from]
  holding: bottle
  context: []
  text: keep it away from the person
  expect:
    understood: true
    avoid: [person]
- id: sk-009
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [placement, between]
  holding: green_block
  context: []
  text: put it between the plate and the bowl
  expect: {understood: true, command: place, object: green_block, relation: between}
- id: sk-013
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [move, toward]
  holding: mug
  context: []
  text: move it towards the person
  expect: {understood: true, command: move, reference: person, relation: toward}
- id: sk-014
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [absent_colour]
  holding: null
  context: []
  text: pick up the red plate
  expect: {understood: false}
- id: sk-016
  scene: scenes/simple_kitchen.yaml
  voice: chatty
  tags: [conversation, correction, placement]
  holding: green_block
  context: [put it in the bowl]
  text: no, not the bowl, the plate
  expect: {understood: true, object: green_block, reference: plate, relation: 'on'}
- id: sk-018
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [put_down, speed]
  holding: mug
  context: []
  text: put it down gently
  expect: {understood: true, object: mug, speed: slow}
- id: sk-019
  scene: scenes/simple_kitchen.yaml
  voice: plain
  tags: [two_clause, orientation]
  holding: null
  context: []
  text: grab the bottle and keep it upright
  expect: {understood: true, object: bottle, orientation: upright}
- id: sk-020
  scene: scenes/simple_kitchen.yaml
  voice: chatty
  tags: [setup_sentence, perspective]
  holding: null
  context: []
  text: There's a green block and a green bottle. I want the one on my right.
  expect: {understood: true, command: pick_up, object: green_block}
- id: st-006
  scene: scenes/simple_two_blocks.yaml
  voice: precise
  tags: [placement, distance, imperial, unattributed_perspective]
  holding: green_block
  context: []
  text: set it down 10 inches in front of the box
  expect: {understood: true, command: place, object: green_block, reference: box, relation: in_front_of, distance_m: 0.254}
- id: st-007
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [move, distance, number_word, perspective]
  holding: green_block
  context: []
  text: move it half a metre to your left
  expect: {understood: true, command: move, direction: left, distance_m: 0.5}
- id: st-008
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [move, perspective]
  holding: red_block
  context: []
  text: move it to my right a bit
  expect: {understood: true, command: move, direction: left}
- id: st-011
  scene: scenes/simple_two_blocks.yaml
  voice: terse
  tags: [stop, filler]
  holding: null
  context: []
  text: ok stop
  expect: {understood: true, command: stop}
- id: st-012
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [release]
  holding: green_block
  context: []
  text: let go of it
  expect: {understood: true, command: release}
- id: st-013
  scene: scenes/simple_two_blocks.yaml
  voice: precise
  tags: [negation_select, relative_clause]
  holding: null
  context: []
  text: Pick up the block which is not red.
  expect: {understood: true, command: pick_up, object: green_block}
- id: st-014
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [negation_select, ambiguous]
  holding: null
  context: []
  text: grab the one that isn't green
  expect: {ambiguous: true}
- id: st-015
  scene: scenes/simple_two_blocks.yaml
  voice: plain
  tags: [placement, on_top]
  holding: null
  context: []
  text: put the green block on top of the red block
  expect: {understood: true, object: green_block, reference: red_block, relation: 'on'}
- id: st-017
  scene: scenes/simple_two_blocks.yaml
  voice: chatty
  tags: [filler, clause_order]
  holding: null
  context: []
  text: yeah so, um, I think the red one, could you pick it up
  expect: {understood: true, command: pick_up, object: red_block}
- id: st-019
  scene: scenes/simple_two_blocks.yaml
  voice: polite
  tags: [polite, placement, in]
  holding: null
  context: []
  text: When you get a chance, I need you to put the green block in the box.
  expect: {understood: true, object: green_block, reference: box, relation: in}
- id: st-022
  scene: scenes/simple_two_blocks.yaml
  voice: careless
  tags: [no_apostrophe, negation_task]
  holding: red_block
  context: []
  text: dont put it on the green one
  expect:
    understood: true
    negated: true
    avoid: [green_block]
