# dev3: a third dev set of human-style commands (381 items, ids d3-001 ... d3-381).
#
# Written by hand by one helper session ("fresh3") of the thirteenth session of this project, on
# 2026-12-17, under the calibration set's rules: that session did not open, grep or list anything
# under dgg_drake/grounding/ (corpus generator, lexicon, parser, model), any test, benchmarks/
# bench_grounding.py, docs/evaluation.md or the other item files (dev.yaml, dev2.yaml, test.yaml,
# calibration.yaml); it did not ground any item with the Grounder or `dgg-drake ground` and did not
# run the grounding benchmark. It read only this directory's README.md and check_items.py, the scene
# files, dgg_drake/scenario.py and dgg_drake/vocabulary.py. Every command and every expectation was
# written by hand; the expected objects were worked out from the scene geometry with a scratch script
# kept outside the repository (speaker-frame and robot-frame orders, distances to the speaker at
# (1.6, 0, 1.6) and to the robot base, gaps between objects) and checked a second time by a separate
# scratch script that recomputes the object of 121 ordinal, superlative and relation items.
#
# Scenes: 12 (9 cluttered by check_items' test). Five are new, made for this set, with layouts unlike
# the earlier scenes (234 items use them):
#   scenes/fresh3_lshape.yaml      an L of nine red/blue/yellow blocks, a plate with a block, a mug (52 items)
#   scenes/fresh3_diagonal.yaml    a diagonal line of seven green/blue blocks, cups, a bowl (48 items)
#   scenes/fresh3_around_box.yaml  red/green blocks around and on a box, two yellow cups (47 items)
#   scenes/fresh3_grid.yaml        a 3x4 grid with three gaps, blocks of three sizes, a cup (49 items)
#   scenes/fresh3_containers.yaml  an open box, two bowls of different sizes, two stacked books with a
#                                  mug on top, a plate, a small and a large yellow block (38 items)
# Reused: clutter_rows (31), clutter_landmarks (25), clutter_groups (26), fresh_stacks (20),
# simple_kitchen (17), simple_desk (15), simple_cups (13).
#
# 45 items (12%) are ones the robot should not act on (30 understood: false, 15 ambiguous: true).
# 4 items tagged unattributed_perspective read map words ("top left of the grid") or a bare left/right
# in the speaker's frame. "Closest to me" is the 3-D distance from the speaker's position; a pick's
# correction has holding: null; `expect` holds only the fields the writer was sure of.
items:
  - id: d3-001
    scene: scenes/fresh3_lshape.yaml
    voice: terse
    tags: [ordinal, perspective, row]
    holding: null
    context: []
    text: "2nd block from my left, front row"
    expect: {understood: true, command: pick_up, object: a02}
  - id: d3-002
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [ordinal, perspective, row]
    holding: null
    context: []
    text: "Pick up the third block from your left in the row along my edge of the table."
    expect: {understood: true, command: pick_up, object: a04}
  - id: d3-003
    scene: scenes/fresh3_lshape.yaml
    voice: precise
    tags: [ordinal, perspective, row]
    holding: null
    context: []
    text: "In the long row of six blocks closest to me, take the fifth block counting from my right."
    expect: {understood: true, command: pick_up, object: a02}
  - id: d3-004
    scene: scenes/fresh3_lshape.yaml
    voice: careless
    tags: [ordinal, perspective, row, typo]
    holding: null
    context: []
    text: "grab the 4th blok from ur right in the long row"
    expect: {understood: true, command: pick_up, object: a04}
  - id: d3-005
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [ordinal, abstain, row]
    holding: null
    context: []
    text: "Pick up the seventh block in the row nearest me, counting from my left."
    expect: {understood: false}
  - id: d3-006
    scene: scenes/fresh3_lshape.yaml
    voice: chatty
    tags: [ordinal, perspective, row, colour]
    holding: null
    context: []
    text: "Okay so, looking at the reds in that long row by me, I'd like the second one counting from my right, please."
    expect: {understood: true, command: pick_up, object: a03}
  - id: d3-007
    scene: scenes/fresh3_lshape.yaml
    voice: precise
    tags: [ordinal, perspective, row, colour]
    holding: null
    context: []
    text: "Of the red blocks in the row along my side, pick the third one from your left."
    expect: {understood: true, command: pick_up, object: a01}
  - id: d3-008
    scene: scenes/fresh3_lshape.yaml
    voice: terse
    tags: [region, group]
    holding: null
    context: []
    text: "corner block of the L"
    expect: {understood: true, command: pick_up, object: a01}
  - id: d3-009
    scene: scenes/fresh3_lshape.yaml
    voice: chatty
    tags: [region, group, superlative]
    holding: null
    context: []
    text: "The blocks make a sort of L shape, right? Take the one at the very end of the short leg, the end that's furthest away from me."
    expect: {understood: true, command: pick_up, object: a09}
  - id: d3-010
    scene: scenes/fresh3_lshape.yaml
    voice: precise
    tags: [ordinal, group, map_words]
    holding: null
    context: []
    text: "In the short leg of the L that runs away from me, not counting the corner block, pick up the second block."
    expect: {understood: true, command: pick_up, object: a08}
  - id: d3-011
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [relation, 'on', colour]
    holding: null
    context: []
    text: "Pick up the yellow block that is sitting on the plate."
    expect: {understood: true, command: pick_up, object: a11}
  - id: d3-012
    scene: scenes/fresh3_lshape.yaml
    voice: terse
    tags: [reduced_relative, colour]
    holding: null
    context: []
    text: "yellow one on the plate"
    expect: {understood: true, command: pick_up, object: a11}
  - id: d3-013
    scene: scenes/fresh3_lshape.yaml
    voice: polite
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Could you please pick up the red block that's closest to me?"
    expect: {understood: true, command: pick_up, object: a03}
  - id: d3-014
    scene: scenes/fresh3_lshape.yaml
    voice: careless
    tags: [superlative, perspective, colour, typo]
    holding: null
    context: []
    text: "pick the blue 1 closest 2 me"
    expect: {understood: true, command: pick_up, object: a05}
  - id: d3-015
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Take the red block nearest to you."
    expect: {understood: true, command: pick_up, object: a09}
  - id: d3-016
    scene: scenes/fresh3_lshape.yaml
    voice: precise
    tags: [superlative, colour, perspective]
    holding: null
    context: []
    text: "Pick up the yellow block that is farthest from me."
    expect: {understood: true, command: pick_up, object: a08}
  - id: d3-017
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [between, colour, row]
    holding: null
    context: []
    text: "Pick up the red block between the blue one and the yellow one."
    expect: {understood: true, command: pick_up, object: a03}
  - id: d3-018
    scene: scenes/fresh3_lshape.yaml
    voice: chatty
    tags: [between, colour, row]
    holding: null
    context: []
    text: "There's a blue block sitting between two red ones, can you grab that one for me?"
    expect: {understood: true, command: pick_up, object: a02}
  - id: d3-019
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [between, colour, ambiguous]
    holding: null
    context: []
    text: "Pick up the blue block that's between a red block and a yellow block."
    expect: {ambiguous: true}
  - id: d3-020
    scene: scenes/fresh3_lshape.yaml
    voice: terse
    tags: [superlative, perspective, colour, ambiguous]
    holding: null
    context: []
    text: "red block farthest to my left"
    expect: {ambiguous: true}
  - id: d3-021
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block farthest to your left."
    expect: {understood: true, command: pick_up, object: a06}
  - id: d3-022
    scene: scenes/fresh3_lshape.yaml
    voice: polite
    tags: [superlative, relation, question]
    holding: null
    context: []
    text: "Can you hand me the block that's nearest to the mug?"
    expect: {understood: true, command: pick_up, object: a11}
  - id: d3-023
    scene: scenes/fresh3_lshape.yaml
    voice: polite
    tags: [relation, negation, colour]
    holding: null
    context: []
    text: "Would you mind picking up the yellow block that is not on the plate and not in the row by me?"
    expect: {understood: true, command: pick_up, object: a08}
  - id: d3-024
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the green block."
    expect: {understood: false}
  - id: d3-025
    scene: scenes/fresh3_lshape.yaml
    voice: terse
    tags: [colour, category, abstain]
    holding: null
    context: []
    text: "the red cup"
    expect: {understood: false}
  - id: d3-026
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [placement, 'on']
    holding: a04
    context: []
    text: "Put it on the plate."
    expect: {understood: true, command: place, object: a04, reference: a10, relation: 'on'}
  - id: d3-027
    scene: scenes/fresh3_lshape.yaml
    voice: careless
    tags: [placement, relation, perspective, distance]
    holding: a05
    context: []
    text: "put it like 10cm left of the mug, my left"
    expect: {understood: true, command: place, object: a05, reference: a12, relation: left_of, perspective: speaker, distance_m: 0.1}
  - id: d3-028
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [move, perspective, distance]
    holding: a04
    context: []
    text: "Move it 10 cm to my left."
    expect: {understood: true, command: move, object: a04, direction: right, distance_m: 0.1}
  - id: d3-029
    scene: scenes/fresh3_lshape.yaml
    voice: terse
    tags: [move, perspective]
    holding: a02
    context: []
    text: "towards me a bit"
    expect: {understood: true, command: move, object: a02, direction: forward}
  - id: d3-030
    scene: scenes/fresh3_lshape.yaml
    voice: chatty
    tags: [move, distance]
    holding: a06
    context: []
    text: "Hmm, now that you've got it, just slide it about five centimetres towards yourself, would you?"
    expect: {understood: true, command: move, object: a06, direction: back, distance_m: 0.05}
  - id: d3-031
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [placement, next_to, colour]
    holding: a09
    context: []
    text: "Put it down next to the blue mug."
    expect: {understood: true, command: place, object: a09, reference: a12, relation: next_to}
  - id: d3-032
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [conversation, correction, row]
    holding: null
    context: ["Pick up the second block from my left in the row by me."]
    text: "No, the other way round, from my right."
    expect: {understood: true, command: pick_up, object: a05}
  - id: d3-033
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [conversation, correction, colour]
    holding: null
    context: ["Grab the red block nearest to me."]
    text: "Sorry, I meant the blue one nearest to me."
    expect: {understood: true, command: pick_up, object: a05}
  - id: d3-034
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [pick_and_place, 'on', relation]
    holding: null
    context: []
    text: "Pick up the yellow block in the middle of the front row and put it on the plate."
    expect: {object: a04, reference: a10, relation: 'on'}
  - id: d3-035
    scene: scenes/fresh3_lshape.yaml
    voice: precise
    tags: [pick_and_place, relative_clause, 'on']
    holding: null
    context: []
    text: "Take the block that is at the corner of the L and place it on the plate next to the yellow one."
    expect: {object: a01, reference: a10, relation: 'on'}
  - id: d3-036
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [release]
    holding: a03
    context: []
    text: "Okay, let go."
    expect: {understood: true, command: release}
  - id: d3-037
    scene: scenes/fresh3_lshape.yaml
    voice: terse
    tags: [stop]
    holding: a03
    context: []
    text: "stop!"
    expect: {understood: true, command: stop}
  - id: d3-038
    scene: scenes/fresh3_lshape.yaml
    voice: polite
    tags: [placement, speed, 'on']
    holding: a07
    context: []
    text: "Please set it on the plate, slowly."
    expect: {understood: true, command: place, object: a07, reference: a10, relation: 'on', speed: slow}
  - id: d3-039
    scene: scenes/fresh3_lshape.yaml
    voice: chatty
    tags: [long, ordinal, perspective, relation]
    holding: null
    context: []
    text: "Right, so there's a long row of blocks along the edge nearest me and another line of them going off towards you from my left end, which makes an L. I want you to pick up the block in the long row that sits directly next to the corner one, not the one in the short line."
    expect: {understood: true, command: pick_up, object: a02}
  - id: d3-040
    scene: scenes/fresh3_lshape.yaml
    voice: careless
    tags: [nonsense, abstain]
    holding: null
    context: []
    text: "blorp the fizzle thing pls"
    expect: {understood: false}
  - id: d3-041
    scene: scenes/fresh3_lshape.yaml
    voice: chatty
    tags: [long, group, ordinal, superlative, perspective]
    holding: null
    context: []
    text: "I'm going to describe this carefully because there are a lot of blocks. Along the edge of the table nearest to me there's a line of six, and from the left end of that line, my left, another line of three runs away from me toward you. Look at that shorter line, ignore the corner, and pick up the block at the far end of it, the one closest to you."
    expect: {understood: true, command: pick_up, object: a09}
  - id: d3-042
    scene: scenes/fresh3_lshape.yaml
    voice: precise
    tags: [superlative, region, colour]
    holding: null
    context: []
    text: "Pick up the red block closest to the edge of the table on your side."
    expect: {understood: true, command: pick_up, object: a09}
  - id: d3-043
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [superlative, relation, colour]
    holding: null
    context: []
    text: "Pick up the yellow block farthest from the plate."
    expect: {understood: true, command: pick_up, object: a08}
  - id: d3-044
    scene: scenes/fresh3_lshape.yaml
    voice: polite
    tags: [category, question]
    holding: null
    context: []
    text: "Would you grab the mug for me?"
    expect: {understood: true, command: pick_up, object: a12}
  - id: d3-045
    scene: scenes/fresh3_lshape.yaml
    voice: careless
    tags: [negation, group, colour]
    holding: null
    context: []
    text: "dont pick the red ones, just the blue one in the short bit"
    expect: {understood: true, command: pick_up, object: a07}
  - id: d3-046
    scene: scenes/fresh3_lshape.yaml
    voice: careless
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "2nd yellow from ur left"
    expect: {understood: true, command: pick_up, object: a04}
  - id: d3-047
    scene: scenes/fresh3_lshape.yaml
    voice: precise
    tags: [ordinal, perspective, row]
    holding: null
    context: []
    text: "In the long row, the block that's third from the left, mine, not yours."
    expect: {understood: true, command: pick_up, object: a03}
  - id: d3-048
    scene: scenes/fresh3_lshape.yaml
    voice: terse
    tags: [colour, ambiguous]
    holding: null
    context: []
    text: "yellow block"
    expect: {ambiguous: true}
  - id: d3-049
    scene: scenes/fresh3_lshape.yaml
    voice: plain
    tags: [placement, speed, 'on']
    holding: a03
    context: []
    text: "Put it on the plate, quickly."
    expect: {understood: true, command: place, object: a03, reference: a10, relation: 'on', speed: fast}
  - id: d3-050
    scene: scenes/fresh3_lshape.yaml
    voice: chatty
    tags: [long, superlative, relation, row, negation]
    holding: null
    context: []
    text: "Sorry, this is going to be a long one. You know the plate with the yellow block on it, over on my right, closer to you? Leave that yellow block alone. What I actually want is the red block in the long row that's nearest to the plate, the one at the right end of that row from where I'm standing. Can you get it?"
    expect: {understood: true, command: pick_up, object: a06}
  - id: d3-051
    scene: scenes/fresh3_lshape.yaml
    voice: careless
    tags: [relation, next_to, group, colour, typo]
    holding: null
    context: []
    text: "the blue one rite next to the corner block in the short line"
    expect: {understood: true, command: pick_up, object: a07}
  - id: d3-052
    scene: scenes/fresh3_lshape.yaml
    voice: polite
    tags: [conversation, negation, placement, 'on']
    holding: a08
    context: ["Pick up the yellow block in the short leg."]
    text: "Hmm, actually, could you not put it back in the line? Put it on the plate instead, please."
    expect: {understood: true, command: place, object: a08, reference: a10, relation: 'on', negated: true}
  - id: d3-053
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [group, region]
    holding: null
    context: []
    text: "Pick up the block in the middle of the diagonal line."
    expect: {understood: true, command: pick_up, object: d04}
  - id: d3-054
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [group, negation, colour]
    holding: null
    context: []
    text: "blue block not on the line"
    expect: {understood: true, command: pick_up, object: d10}
  - id: d3-055
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [relation, next_to, colour]
    holding: null
    context: []
    text: "Pick up the blue block next to the white cup."
    expect: {understood: true, command: pick_up, object: d10}
  - id: d3-056
    scene: scenes/fresh3_diagonal.yaml
    voice: chatty
    tags: [between, colour, group]
    holding: null
    context: []
    text: "So along that slanted line there's one green block with a blue block on each side of it. That's the one I want, could you pick it up?"
    expect: {understood: true, command: pick_up, object: d06}
  - id: d3-057
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Pick up the second green block from my left."
    expect: {understood: true, command: pick_up, object: d03}
  - id: d3-058
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Pick up the third green block counting from your left."
    expect: {understood: true, command: pick_up, object: d03}
  - id: d3-059
    scene: scenes/fresh3_diagonal.yaml
    voice: careless
    tags: [ordinal, perspective, colour, typo]
    holding: null
    context: []
    text: "gimme the 4th green from ur left"
    expect: {understood: true, command: pick_up, object: d01}
  - id: d3-060
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Take the second blue block from your left."
    expect: {understood: true, command: pick_up, object: d05}
  - id: d3-061
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Take the third blue block from my left."
    expect: {understood: true, command: pick_up, object: d05}
  - id: d3-062
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [ordinal, perspective, colour, abstain]
    holding: null
    context: []
    text: "fifth blue block from my right"
    expect: {understood: false}
  - id: d3-063
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the fourth block from my right."
    expect: {understood: true, command: pick_up, object: d04}
  - id: d3-064
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [ordinal, perspective, group]
    holding: null
    context: []
    text: "Counting along the diagonal from the end nearest me, pick up the third block."
    expect: {understood: true, command: pick_up, object: d03}
  - id: d3-065
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [ordinal, perspective, group, map_words]
    holding: null
    context: []
    text: "Start at the top end of the line, the end furthest from me, and take the second block in from there."
    expect: {understood: true, command: pick_up, object: d06}
  - id: d3-066
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the green block closest to you."
    expect: {understood: true, command: pick_up, object: d06}
  - id: d3-067
    scene: scenes/fresh3_diagonal.yaml
    voice: polite
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Could you get me the blue block that's farthest from you?"
    expect: {understood: true, command: pick_up, object: d02}
  - id: d3-068
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "Pick up the block closest to you."
    expect: {understood: true, command: pick_up, object: d10}
  - id: d3-069
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [superlative, perspective, category]
    holding: null
    context: []
    text: "cup nearest me"
    expect: {understood: true, command: pick_up, object: d09}
  - id: d3-070
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [colour, category]
    holding: null
    context: []
    text: "Pick up the red cup."
    expect: {understood: true, command: pick_up, object: d09}
  - id: d3-071
    scene: scenes/fresh3_diagonal.yaml
    voice: careless
    tags: [colour, category, typo]
    holding: null
    context: []
    text: "pick up teh grey bowl"
    expect: {understood: true, command: pick_up, object: d11}
  - id: d3-072
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [region, perspective, group]
    holding: null
    context: []
    text: "Pick up the block at the end of the line in the corner on my left."
    expect: {understood: true, command: pick_up, object: d01}
  - id: d3-073
    scene: scenes/fresh3_diagonal.yaml
    voice: chatty
    tags: [group, pair, perspective]
    holding: null
    context: []
    text: "Two of the green blocks are right next to each other in the line. Of those two, the one that's nearer to me, please."
    expect: {understood: true, command: pick_up, object: d03}
  - id: d3-074
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [pair, group, perspective]
    holding: null
    context: []
    text: "Of the two green blocks next to each other, take the one closer to you."
    expect: {understood: true, command: pick_up, object: d04}
  - id: d3-075
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [relation, category, colour]
    holding: null
    context: []
    text: "Pick up the white cup."
    expect: {understood: true, command: pick_up, object: d08}
  - id: d3-076
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [colour, category, ambiguous]
    holding: null
    context: []
    text: "Pick up the cup."
    expect: {ambiguous: true}
  - id: d3-077
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [colour, abstain]
    holding: null
    context: []
    text: "yellow block"
    expect: {understood: false}
  - id: d3-078
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [category, abstain]
    holding: null
    context: []
    text: "Pick up the plate."
    expect: {understood: false}
  - id: d3-079
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [placement, in]
    holding: d05
    context: []
    text: "Put it in the bowl."
    expect: {understood: true, command: place, object: d05, reference: d11, relation: in}
  - id: d3-080
    scene: scenes/fresh3_diagonal.yaml
    voice: polite
    tags: [placement, next_to]
    holding: d04
    context: []
    text: "Would you set it down beside the red cup, please?"
    expect: {understood: true, command: place, object: d04, reference: d09, relation: next_to}
  - id: d3-081
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [placement, relation, perspective, distance]
    holding: d02
    context: []
    text: "Place it 15 centimetres in front of the white cup, in front from my side."
    expect: {understood: true, command: place, object: d02, reference: d08, relation: in_front_of, perspective: speaker, distance_m: 0.15}
  - id: d3-082
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [placement, relation, perspective]
    holding: d07
    context: []
    text: "Put it behind the bowl, from your point of view."
    expect: {understood: true, command: place, object: d07, reference: d11, relation: behind, perspective: robot}
  - id: d3-083
    scene: scenes/fresh3_diagonal.yaml
    voice: careless
    tags: [move, distance, perspective]
    holding: d06
    context: []
    text: "move it 2 inches to ur right"
    expect: {understood: true, command: move, object: d06, direction: right, distance_m: 0.0508}
  - id: d3-084
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [move]
    holding: d03
    context: []
    text: "Lift it up a little."
    expect: {understood: true, command: move, object: d03, direction: up}
  - id: d3-085
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [negation, placement, in]
    holding: d01
    context: []
    text: "Don't put it in the bowl."
    expect: {understood: true, negated: true, avoid: [d11]}
  - id: d3-086
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["Pick up the blue block next to the white cup."]
    text: "No, sorry, the blue one at the far end of the line, away from me."
    expect: {understood: true, command: pick_up, object: d07}
  - id: d3-087
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [conversation, correction, ordinal]
    holding: null
    context: ["Pick up the second green block from my left."]
    text: "No, the other one, the third."
    expect: {understood: true, command: pick_up, object: d04}
  - id: d3-088
    scene: scenes/fresh3_diagonal.yaml
    voice: chatty
    tags: [pick_and_place, in, group, perspective]
    holding: null
    context: []
    text: "Okay, last thing, grab the green block at my end of the line, the very end, and pop it in the bowl, thanks."
    expect: {object: d01, reference: d11, relation: in}
  - id: d3-089
    scene: scenes/fresh3_diagonal.yaml
    voice: polite
    tags: [pick_and_place, next_to, group]
    holding: null
    context: []
    text: "Please take the blue block at the far end of the line, the end nearest you, and place it next to the white cup."
    expect: {object: d07, reference: d08, relation: next_to}
  - id: d3-090
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [release]
    holding: d05
    context: []
    text: "drop it"
    expect: {understood: true, command: release}
  - id: d3-091
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [group, superlative, perspective]
    holding: null
    context: []
    text: "Pick up the block at the end of the line that's farthest from me."
    expect: {understood: true, command: pick_up, object: d07}
  - id: d3-092
    scene: scenes/fresh3_diagonal.yaml
    voice: polite
    tags: [category, question]
    holding: null
    context: []
    text: "Is it possible for you to pass me the red cup?"
    expect: {understood: true, command: pick_up, object: d09}
  - id: d3-093
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [superlative, region, colour]
    holding: null
    context: []
    text: "Pick up the green block closest to the edge of the table nearest me."
    expect: {understood: true, command: pick_up, object: d01}
  - id: d3-094
    scene: scenes/fresh3_diagonal.yaml
    voice: chatty
    tags: [reduced_relative, superlative, group, colour]
    holding: null
    context: []
    text: "So of the blue blocks sitting on the slanted line, I'd like the one closest to the white cup, if that makes sense."
    expect: {understood: true, command: pick_up, object: d02}
  - id: d3-095
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [conversation, move, distance]
    holding: d04
    context: ["Pick up the block in the middle of the line."]
    text: "Now move it 10 centimetres back towards you."
    expect: {understood: true, command: move, object: d04, direction: back, distance_m: 0.1}
  - id: d3-096
    scene: scenes/fresh3_diagonal.yaml
    voice: careless
    tags: [placement, near]
    holding: d10
    context: []
    text: "ok put it near teh red cup"
    expect: {understood: true, command: place, object: d10, reference: d09, relation: near}
  - id: d3-097
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [region, map_words, perspective, category]
    holding: null
    context: []
    text: "Pick up the cup in the back corner on my left."
    expect: {understood: true, command: pick_up, object: d08}
  - id: d3-098
    scene: scenes/fresh3_diagonal.yaml
    voice: chatty
    tags: [long, negation, pair, superlative, perspective]
    holding: null
    context: []
    text: "Right, okay. There's a line of blocks going corner to corner across the table. Somewhere near the middle of it, two green blocks sit one after the other. Don't take either of those. I want the green block on the line that's closest to you, the robot, at the far end, next to the last blue."
    expect: {understood: true, command: pick_up, object: d06}
  - id: d3-099
    scene: scenes/fresh3_diagonal.yaml
    voice: careless
    tags: [superlative, relation, colour]
    holding: null
    context: []
    text: "can u pick up the blue 1 furthest from the bowl"
    expect: {understood: true, command: pick_up, object: d07}
  - id: d3-100
    scene: scenes/fresh3_diagonal.yaml
    voice: polite
    tags: [move, speed, orientation, perspective]
    holding: d09
    context: []
    text: "Would you mind keeping it upright and moving it slowly toward me?"
    expect: {understood: true, command: move, object: d09, direction: forward, speed: slow, orientation: upright}
  - id: d3-101
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, 'on', colour]
    holding: null
    context: []
    text: "Pick up the red block on top of the box."
    expect: {understood: true, command: pick_up, object: b05}
  - id: d3-102
    scene: scenes/fresh3_around_box.yaml
    voice: terse
    tags: [relation, 'on']
    holding: null
    context: []
    text: "block on the box"
    expect: {understood: true, command: pick_up, object: b05}
  - id: d3-103
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, in_front_of, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block in front of the box, on my side."
    expect: {understood: true, command: pick_up, object: b01}
  - id: d3-104
    scene: scenes/fresh3_around_box.yaml
    voice: precise
    tags: [between, colour, perspective]
    holding: null
    context: []
    text: "Take the green block that sits between the box and you."
    expect: {understood: true, command: pick_up, object: b02}
  - id: d3-105
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, behind, perspective, colour]
    holding: null
    context: []
    text: "Pick up the green block behind the box, seen from where I stand."
    expect: {understood: true, command: pick_up, object: b02}
  - id: d3-106
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, left_of, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block to the left of the box, my left."
    expect: {understood: true, command: pick_up, object: b03}
  - id: d3-107
    scene: scenes/fresh3_around_box.yaml
    voice: careless
    tags: [relation, right_of, perspective, typo]
    holding: null
    context: []
    text: "the block rite next to the box on ur right"
    expect: {understood: true, command: pick_up, object: b03}
  - id: d3-108
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, next_to, perspective, colour]
    holding: null
    context: []
    text: "Get the green block right next to the box on your left side."
    expect: {understood: true, command: pick_up, object: b04}
  - id: d3-109
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [relation, right_of, perspective, colour]
    holding: null
    context: []
    text: "See the red block sitting just in front of the box? There's a green one to its right, my right. Could you take that green one?"
    expect: {understood: true, command: pick_up, object: b06}
  - id: d3-110
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block farthest from me."
    expect: {understood: true, command: pick_up, object: b07}
  - id: d3-111
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block closest to you."
    expect: {understood: true, command: pick_up, object: b07}
  - id: d3-112
    scene: scenes/fresh3_around_box.yaml
    voice: terse
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "green closest to me"
    expect: {understood: true, command: pick_up, object: b06}
  - id: d3-113
    scene: scenes/fresh3_around_box.yaml
    voice: precise
    tags: [ordinal, superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the second closest green block to me."
    expect: {understood: true, command: pick_up, object: b04}
  - id: d3-114
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [superlative, relation, colour]
    holding: null
    context: []
    text: "Take the red block closest to the yellow cup on my left."
    expect: {understood: true, command: pick_up, object: b03}
  - id: d3-115
    scene: scenes/fresh3_around_box.yaml
    voice: polite
    tags: [region, perspective, category]
    holding: null
    context: []
    text: "Could you please hand me the yellow cup in the corner on my left?"
    expect: {understood: true, command: pick_up, object: b09}
  - id: d3-116
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [colour, category, perspective]
    holding: null
    context: []
    text: "Pick up the yellow cup on your left."
    expect: {understood: true, command: pick_up, object: b10}
  - id: d3-117
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [category, ambiguous]
    holding: null
    context: []
    text: "Pick up the yellow cup."
    expect: {ambiguous: true}
  - id: d3-118
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [category]
    holding: null
    context: []
    text: "Pick up the box."
    expect: {understood: true, command: pick_up, object: b00}
  - id: d3-119
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [surrounded, relative_clause, 'on']
    holding: null
    context: []
    text: "There's a thing in the middle that's got blocks all around it. I want the block that's sitting on top of that thing."
    expect: {understood: true, command: pick_up, object: b05}
  - id: d3-120
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [group, lone, colour, region]
    holding: null
    context: []
    text: "Pick up the red block that's off on its own, away from the box."
    expect: {understood: true, command: pick_up, object: b07}
  - id: d3-121
    scene: scenes/fresh3_around_box.yaml
    voice: polite
    tags: [negation, superlative, colour]
    holding: null
    context: []
    text: "Could you pick up whichever green block is furthest from me? Not any of the ones by the box."
    expect: {understood: true, command: pick_up, object: b08}
  - id: d3-122
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the blue block."
    expect: {understood: false}
  - id: d3-123
    scene: scenes/fresh3_around_box.yaml
    voice: terse
    tags: [category, abstain]
    holding: null
    context: []
    text: "the laptop"
    expect: {understood: false}
  - id: d3-124
    scene: scenes/fresh3_around_box.yaml
    voice: careless
    tags: [colour, category, abstain, typo]
    holding: null
    context: []
    text: "grab the purpel cup"
    expect: {understood: false}
  - id: d3-125
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [ordinal, abstain, colour]
    holding: null
    context: []
    text: "Pick up the fifth red block from my left."
    expect: {understood: false}
  - id: d3-126
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [placement, 'on']
    holding: b02
    context: []
    text: "Put it on the box."
    expect: {understood: true, command: place, object: b02, reference: b00, relation: 'on'}
  - id: d3-127
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [placement, next_to]
    holding: b07
    context: []
    text: "Put it next to the yellow cup on my right."
    expect: {understood: true, command: place, object: b07, reference: b10, relation: next_to}
  - id: d3-128
    scene: scenes/fresh3_around_box.yaml
    voice: precise
    tags: [placement, relation, perspective, distance]
    holding: b04
    context: []
    text: "Place it twenty centimetres to the right of the box, from your side."
    expect: {understood: true, command: place, object: b04, reference: b00, relation: right_of, perspective: robot, distance_m: 0.2}
  - id: d3-129
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [placement, away_from]
    holding: b03
    context: []
    text: "Just put it down somewhere well away from the box, I don't care where exactly."
    expect: {understood: true, command: place, object: b03, reference: b00, relation: away_from}
  - id: d3-130
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [negation, placement, 'on']
    holding: b01
    context: []
    text: "Put it down, but not on the box."
    expect: {understood: true, command: place, object: b01, negated: true, avoid: [b00]}
  - id: d3-131
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [move, distance]
    holding: b06
    context: []
    text: "Move it half a metre towards you."
    expect: {understood: true, command: move, object: b06, direction: back, distance_m: 0.5}
  - id: d3-132
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [move, perspective]
    holding: b08
    context: []
    text: "Move it a little to my right."
    expect: {understood: true, command: move, object: b08, direction: left}
  - id: d3-133
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [orientation, keep]
    holding: b09
    context: []
    text: "Keep it upright."
    expect: {understood: true, command: keep, object: b09, orientation: upright}
  - id: d3-134
    scene: scenes/fresh3_around_box.yaml
    voice: polite
    tags: [pick_and_place, orientation]
    holding: null
    context: []
    text: "Please pick up the yellow cup on my right and set it down upside down on the box."
    expect: {object: b10, reference: b00, relation: 'on', orientation: upside_down}
  - id: d3-135
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["Pick up the red block on the box."]
    text: "No, the other red one, the one in front of the box, near me."
    expect: {understood: true, command: pick_up, object: b01}
  - id: d3-136
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [conversation, placement, in_front_of, perspective]
    holding: b02
    context: ["Pick up the green block between the box and you."]
    text: "Great, now put it down in front of the box, on my side."
    expect: {understood: true, command: place, object: b02, reference: b00, relation: in_front_of, perspective: speaker}
  - id: d3-137
    scene: scenes/fresh3_around_box.yaml
    voice: terse
    tags: [between, perspective]
    holding: null
    context: []
    text: "block between the box and me"
    expect: {understood: true, command: pick_up, object: b01}
  - id: d3-138
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [superlative, relation, colour]
    holding: null
    context: []
    text: "Pick up the green block farthest from the box."
    expect: {understood: true, command: pick_up, object: b08}
  - id: d3-139
    scene: scenes/fresh3_around_box.yaml
    voice: careless
    tags: [relation, 'on']
    holding: null
    context: []
    text: "grab the thing on top of the crate"
    expect: {understood: true, command: pick_up, object: b05}
  - id: d3-140
    scene: scenes/fresh3_around_box.yaml
    voice: precise
    tags: [negation, colour, relation]
    holding: null
    context: []
    text: "Pick up a red block, but not the one on top of the box and not the one in front of it on my side."
    expect: {understood: true, command: pick_up, negated: true, avoid: [b05, b01]}
  - id: d3-141
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, under]
    holding: null
    context: []
    text: "Pick up the thing under the red block in the middle."
    expect: {understood: true, command: pick_up, object: b00}
  - id: d3-142
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, 'on', colour, abstain]
    holding: null
    context: []
    text: "Pick up the green block on top of the box."
    expect: {understood: false}
  - id: d3-143
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [placement, speed, in_front_of]
    holding: b05
    context: []
    text: "Quick quick, just put it down in front of the box, any side is fine, fast please."
    expect: {understood: true, command: place, object: b05, reference: b00, relation: in_front_of, speed: fast}
  - id: d3-144
    scene: scenes/fresh3_around_box.yaml
    voice: precise
    tags: [region, superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the green block nearest the corner of the table on my right, on my side."
    expect: {understood: true, command: pick_up, object: b06}
  - id: d3-145
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [conversation, release]
    holding: b05
    context: ["Take the red block off the top of the box."]
    text: "Okay great. Now hold it there for a sec... actually no, just let go of it, drop it right there."
    expect: {understood: true, command: release}
  - id: d3-146
    scene: scenes/fresh3_around_box.yaml
    voice: careless
    tags: [touching, colour, typo]
    holding: null
    context: []
    text: "grab the red thats touching the box"
    expect: {understood: true, command: pick_up, object: b05}
  - id: d3-147
    scene: scenes/fresh3_around_box.yaml
    voice: polite
    tags: [between, region, question]
    holding: null
    context: []
    text: "Can you hand me the block that's between the box and the edge of the table on your side?"
    expect: {understood: true, command: pick_up, object: b02}
  - id: d3-148
    scene: scenes/fresh3_grid.yaml
    voice: terse
    tags: [size, colour]
    holding: null
    context: []
    text: "big orange block"
    expect: {understood: true, command: pick_up, object: n01}
  - id: d3-149
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, colour]
    holding: null
    context: []
    text: "Pick up the small orange block."
    expect: {understood: true, command: pick_up, object: n03}
  - id: d3-150
    scene: scenes/fresh3_grid.yaml
    voice: careless
    tags: [size, colour, typo]
    holding: null
    context: []
    text: "the lil purple one"
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-151
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, colour]
    holding: null
    context: []
    text: "Pick up the largest purple block."
    expect: {understood: true, command: pick_up, object: n06}
  - id: d3-152
    scene: scenes/fresh3_grid.yaml
    voice: polite
    tags: [size, colour]
    holding: null
    context: []
    text: "Would you pass me the smaller of the two white blocks?"
    expect: {understood: true, command: pick_up, object: n04}
  - id: d3-153
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, colour, superlative]
    holding: null
    context: []
    text: "Pick up the biggest white block."
    expect: {understood: true, command: pick_up, object: n09}
  - id: d3-154
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, colour, ambiguous]
    holding: null
    context: []
    text: "Pick up the medium sized orange block."
    expect: {ambiguous: true}
  - id: d3-155
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [row, colour]
    holding: null
    context: []
    text: "Pick up the orange block in the middle row."
    expect: {understood: true, command: pick_up, object: n05}
  - id: d3-156
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [row, colour, perspective]
    holding: null
    context: []
    text: "Take the orange block in the row nearest to you."
    expect: {understood: true, command: pick_up, object: n08}
  - id: d3-157
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [superlative, relation, colour]
    holding: null
    context: []
    text: "Pick up the orange block closest to the pink cup."
    expect: {understood: true, command: pick_up, object: n03}
  - id: d3-158
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [ordinal, row, perspective]
    holding: null
    context: []
    text: "In the row closest to me, pick up the second block from my left."
    expect: {understood: true, command: pick_up, object: n02}
  - id: d3-159
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [ordinal, row, perspective]
    holding: null
    context: []
    text: "Pick up the third block from my left in the front row."
    expect: {understood: true, command: pick_up, object: n03}
  - id: d3-160
    scene: scenes/fresh3_grid.yaml
    voice: terse
    tags: [ordinal, row, perspective, abstain]
    holding: null
    context: []
    text: "4th block from my left in the front row"
    expect: {understood: false}
  - id: d3-161
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [ordinal, row, perspective]
    holding: null
    context: []
    text: "Pick up the first block from your left in the back row."
    expect: {understood: true, command: pick_up, object: n09}
  - id: d3-162
    scene: scenes/fresh3_grid.yaml
    voice: careless
    tags: [ordinal, row, perspective, typo]
    holding: null
    context: []
    text: "middle row, 3rd from ur right"
    expect: {understood: true, command: pick_up, object: n06}
  - id: d3-163
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [region, map_words, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the block in the top left corner of the grid."
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-164
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [region, map_words, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the block at the bottom right of the grid."
    expect: {understood: true, command: pick_up, object: n03}
  - id: d3-165
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [region, map_words, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the block at the bottom left of the grid."
    expect: {understood: true, command: pick_up, object: n01}
  - id: d3-166
    scene: scenes/fresh3_grid.yaml
    voice: chatty
    tags: [relation, behind, perspective, colour]
    holding: null
    context: []
    text: "See the purple one in the front row, the normal-sized one? Give me the block that's directly behind it from where I'm standing."
    expect: {understood: true, command: pick_up, object: n04}
  - id: d3-167
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [relation, in_front_of, perspective, size]
    holding: null
    context: []
    text: "Pick up the block in front of the big white block, from my side."
    expect: {understood: true, command: pick_up, object: n05}
  - id: d3-168
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the white block closest to me."
    expect: {understood: true, command: pick_up, object: n04}
  - id: d3-169
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the purple block nearest to you."
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-170
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [superlative, perspective, colour, ambiguous]
    holding: null
    context: []
    text: "Pick up the orange block farthest from you."
    expect: {ambiguous: true}
  - id: d3-171
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [between, size, row]
    holding: null
    context: []
    text: "Pick up the block between the big orange one and the small orange one."
    expect: {understood: true, command: pick_up, object: n02}
  - id: d3-172
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [between, row, size]
    holding: null
    context: []
    text: "In the middle row, take the block between the white one and the large purple one."
    expect: {understood: true, command: pick_up, object: n05}
  - id: d3-173
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [category]
    holding: null
    context: []
    text: "Pick up the pink cup."
    expect: {understood: true, command: pick_up, object: n10}
  - id: d3-174
    scene: scenes/fresh3_grid.yaml
    voice: terse
    tags: [category, colour, abstain]
    holding: null
    context: []
    text: "the orange cup"
    expect: {understood: false}
  - id: d3-175
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the green block."
    expect: {understood: false}
  - id: d3-176
    scene: scenes/fresh3_grid.yaml
    voice: polite
    tags: [placement, relation, in_front_of]
    holding: n07
    context: []
    text: "Please put it down in front of the pink cup."
    expect: {understood: true, command: place, object: n07, reference: n10, relation: in_front_of}
  - id: d3-177
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [placement, relation, perspective, distance]
    holding: n03
    context: []
    text: "Put it 10 centimetres to the left of the big white block, your left."
    expect: {understood: true, command: place, object: n03, reference: n09, relation: left_of, perspective: robot, distance_m: 0.1}
  - id: d3-178
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [placement, between, row]
    holding: n05
    context: []
    text: "Put it between the purple block and the small orange block in the front row."
    expect: {understood: true, command: place, object: n05, relation: between}
  - id: d3-179
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [move, distance, perspective]
    holding: n08
    context: []
    text: "Move it 20 cm to my left."
    expect: {understood: true, command: move, object: n08, direction: right, distance_m: 0.2}
  - id: d3-180
    scene: scenes/fresh3_grid.yaml
    voice: careless
    tags: [move, perspective]
    holding: n04
    context: []
    text: "now push it away from me abit"
    expect: {understood: true, command: move, object: n04, direction: back}
  - id: d3-181
    scene: scenes/fresh3_grid.yaml
    voice: chatty
    tags: [speed, placement, next_to]
    holding: n09
    context: []
    text: "Okay, carefully now, go slow, and set it down right beside the pink cup."
    expect: {understood: true, command: place, object: n09, reference: n10, relation: next_to, speed: slow}
  - id: d3-182
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [conversation, correction, size]
    holding: null
    context: ["Pick up the big purple block."]
    text: "No, the small one."
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-183
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [conversation, negation, colour]
    holding: null
    context: ["Pick up an orange block."]
    text: "Not that one, the big one."
    expect: {understood: true, command: pick_up, object: n01}
  - id: d3-184
    scene: scenes/fresh3_grid.yaml
    voice: chatty
    tags: [group, one_of, colour]
    holding: null
    context: []
    text: "Just grab one of the orange blocks in the back two rows, whichever is easiest for you."
    expect: {understood: true, ambiguous: false}
  - id: d3-185
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [long, row, ordinal, negation]
    holding: null
    context: []
    text: "The blocks are laid out in three rows of four places, with a few places empty. Look at the row in the middle, skip the white block, and pick up the block that comes after it when you go towards my right."
    expect: {understood: true, command: pick_up, object: n05}
  - id: d3-186
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, superlative, perspective]
    holding: null
    context: []
    text: "Pick up the small block nearest me."
    expect: {understood: true, command: pick_up, object: n03}
  - id: d3-187
    scene: scenes/fresh3_grid.yaml
    voice: terse
    tags: [size, row]
    holding: null
    context: []
    text: "big block in the back row"
    expect: {understood: true, command: pick_up, object: n09}
  - id: d3-188
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, row]
    holding: null
    context: []
    text: "Pick up the big block in the middle row."
    expect: {understood: true, command: pick_up, object: n06}
  - id: d3-189
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [ordinal, row, perspective]
    holding: null
    context: []
    text: "Take the block in the second column from my right, in the back row."
    expect: {understood: true, command: pick_up, object: n09}
  - id: d3-190
    scene: scenes/fresh3_grid.yaml
    voice: careless
    tags: [size, colour, superlative]
    holding: null
    context: []
    text: "smallest purple 1"
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-191
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [relation, next_to, size, colour]
    holding: null
    context: []
    text: "Pick up the purple block beside the small orange one."
    expect: {understood: true, command: pick_up, object: n06}
  - id: d3-192
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, colour, abstain]
    holding: null
    context: []
    text: "Pick up the big pink block."
    expect: {understood: false}
  - id: d3-193
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [long, row, region, perspective]
    holding: null
    context: []
    text: "Looking at the grid from where I'm standing, there are three rows. In the row furthest from me, which has one empty place at my right end, pick up the block at my left end of that row."
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-194
    scene: scenes/fresh3_grid.yaml
    voice: careless
    tags: [ordinal, row, superlative, perspective]
    holding: null
    context: []
    text: "2nd row from me, the one on my far right"
    expect: {understood: true, command: pick_up, object: n06}
  - id: d3-195
    scene: scenes/fresh3_grid.yaml
    voice: chatty
    tags: [pick_and_place, size, speed]
    holding: null
    context: []
    text: "Could you, um, grab the big purple one and put it in the empty spot in the back row? Slowly please."
    expect: {object: n06, speed: slow}
  - id: d3-196
    scene: scenes/fresh3_grid.yaml
    voice: terse
    tags: [relation, behind, row, colour]
    holding: null
    context: []
    text: "white block behind the orange one in the middle row"
    expect: {understood: true, command: pick_up, object: n09}
  - id: d3-197
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [size, colour]
    holding: null
    context: []
    text: "Pick up the bigger yellow block."
    expect: {understood: true, command: pick_up, object: c08}
  - id: d3-198
    scene: scenes/fresh3_containers.yaml
    voice: terse
    tags: [size, colour]
    holding: null
    context: []
    text: "little yellow block"
    expect: {understood: true, command: pick_up, object: c07}
  - id: d3-199
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [colour, category, ambiguous]
    holding: null
    context: []
    text: "Pick up the blue bowl."
    expect: {ambiguous: true}
  - id: d3-200
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [size, category]
    holding: null
    context: []
    text: "Pick up the small bowl."
    expect: {understood: true, command: pick_up, object: c02}
  - id: d3-201
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [superlative, perspective, category]
    holding: null
    context: []
    text: "Pick up the bowl closest to me."
    expect: {understood: true, command: pick_up, object: c03}
  - id: d3-202
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [relation, 'on', stack]
    holding: null
    context: []
    text: "Pick up the mug on top of the books."
    expect: {understood: true, command: pick_up, object: c06}
  - id: d3-203
    scene: scenes/fresh3_containers.yaml
    voice: precise
    tags: [relative_clause, stack]
    holding: null
    context: []
    text: "Take the book that the mug is sitting on."
    expect: {understood: true, command: pick_up, object: c05}
  - id: d3-204
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [stack, colour]
    holding: null
    context: []
    text: "Pick up the red book."
    expect: {understood: true, command: pick_up, object: c04}
  - id: d3-205
    scene: scenes/fresh3_containers.yaml
    voice: careless
    tags: [stack, typo]
    holding: null
    context: []
    text: "the book at the botom of the pile"
    expect: {understood: true, command: pick_up, object: c04}
  - id: d3-206
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [relation, next_to, category]
    holding: null
    context: []
    text: "Pick up the bowl next to the box."
    expect: {understood: true, command: pick_up, object: c02}
  - id: d3-207
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [category, container]
    holding: null
    context: []
    text: "Pick up the box."
    expect: {understood: true, command: pick_up, object: c01}
  - id: d3-208
    scene: scenes/fresh3_containers.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "plate"
    expect: {understood: true, command: pick_up, object: c09}
  - id: d3-209
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [relation, next_to, size]
    holding: null
    context: []
    text: "Pick up the block next to the big bowl."
    expect: {understood: true, command: pick_up, object: c08}
  - id: d3-210
    scene: scenes/fresh3_containers.yaml
    voice: polite
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Could you get me the yellow block that's closest to you?"
    expect: {understood: true, command: pick_up, object: c07}
  - id: d3-211
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [placement, in, size]
    holding: c07
    context: []
    text: "Put it in the big bowl."
    expect: {understood: true, command: place, object: c07, reference: c03, relation: in}
  - id: d3-212
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [placement, in, size]
    holding: c08
    context: []
    text: "Put it in the smaller bowl."
    expect: {understood: true, command: place, object: c08, reference: c02, relation: in}
  - id: d3-213
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [placement, in, container]
    holding: c07
    context: []
    text: "Put it in the box."
    expect: {understood: true, command: place, object: c07, reference: c01, relation: in}
  - id: d3-214
    scene: scenes/fresh3_containers.yaml
    voice: chatty
    tags: [placement, 'on']
    holding: c08
    context: []
    text: "Alright, that one can go on the plate over on my right, thanks."
    expect: {understood: true, command: place, object: c08, reference: c09, relation: 'on'}
  - id: d3-215
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [placement, 'on', stack]
    holding: c07
    context: []
    text: "Put it on the green book."
    expect: {understood: true, command: place, object: c07, reference: c05, relation: 'on'}
  - id: d3-216
    scene: scenes/fresh3_containers.yaml
    voice: polite
    tags: [pick_and_place, in, size]
    holding: null
    context: []
    text: "Please pick up the small yellow block and drop it into the box."
    expect: {object: c07, reference: c01, relation: in}
  - id: d3-217
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [pick_and_place, 'on', stack]
    holding: null
    context: []
    text: "Take the mug off the books and put it on the plate."
    expect: {object: c06, reference: c09, relation: 'on'}
  - id: d3-218
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [negation, placement, in]
    holding: c08
    context: []
    text: "Don't put it in the box, put it in the big bowl."
    expect: {understood: true, command: place, object: c08, reference: c03, relation: in, negated: true, avoid: [c01]}
  - id: d3-219
    scene: scenes/fresh3_containers.yaml
    voice: careless
    tags: [negation, placement, in, typo]
    holding: c07
    context: []
    text: "put it in a bowl but not teh small one"
    expect: {understood: true, command: place, object: c07, reference: c03, relation: in, negated: true, avoid: [c02]}
  - id: d3-220
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [orientation, keep]
    holding: c06
    context: []
    text: "Keep the mug upright while you carry it."
    expect: {understood: true, command: keep, object: c06, orientation: upright}
  - id: d3-221
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [orientation, placement, 'on']
    holding: c06
    context: []
    text: "Put it on the plate on its side."
    expect: {understood: true, command: place, object: c06, reference: c09, relation: 'on', orientation: sideways}
  - id: d3-222
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [category, abstain]
    holding: null
    context: []
    text: "Pick up the laptop."
    expect: {understood: false}
  - id: d3-223
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the orange book."
    expect: {understood: false}
  - id: d3-224
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [conversation, correction, size]
    holding: null
    context: ["Pick up the big bowl."]
    text: "Actually no, the other bowl."
    expect: {understood: true, command: pick_up, object: c02}
  - id: d3-225
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [conversation, stop]
    holding: c06
    context: ["Pick up the white mug."]
    text: "Stop, stop."
    expect: {understood: true, command: stop}
  - id: d3-226
    scene: scenes/fresh3_containers.yaml
    voice: chatty
    tags: [long, stack, placement]
    holding: c08
    context: ["Pick up the big yellow block."]
    text: "Okay so now you're holding the big yellow block, I'd like it on top of the pile of books, but I mean on the green book, so you'll have to put it next to the mug up there, gently, slowly."
    expect: {understood: true, command: place, object: c08, reference: c05, relation: 'on', speed: slow}
  - id: d3-227
    scene: scenes/fresh3_containers.yaml
    voice: polite
    tags: [stack, question]
    holding: null
    context: []
    text: "Would you grab the white mug off the top of the books for me?"
    expect: {understood: true, command: pick_up, object: c06}
  - id: d3-228
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [relation, superlative, category]
    holding: null
    context: []
    text: "Pick up the bowl that's farther from the box."
    expect: {understood: true, command: pick_up, object: c03}
  - id: d3-229
    scene: scenes/fresh3_containers.yaml
    voice: chatty
    tags: [placement, in, container]
    holding: c07
    context: []
    text: "Um, the little one goes in the box, yeah? In it, not on it."
    expect: {understood: true, command: place, object: c07, reference: c01, relation: in}
  - id: d3-230
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [superlative, relation, colour]
    holding: null
    context: []
    text: "Pick up the yellow block nearest the books."
    expect: {understood: true, command: pick_up, object: c08}
  - id: d3-231
    scene: scenes/fresh3_containers.yaml
    voice: polite
    tags: [long, pick_and_place, in, size, speed]
    holding: null
    context: []
    text: "When you have a moment, could you take the small yellow block, the tiny one near you, and put it into the large blue bowl that's over by me? Please go slowly so nothing falls over."
    expect: {object: c07, reference: c03, relation: in, speed: slow}
  - id: d3-232
    scene: scenes/fresh3_containers.yaml
    voice: careless
    tags: [pick_and_place, in, negation, size, typo]
    holding: null
    context: []
    text: "put the big yelow block in the box pls, not on the plate"
    expect: {object: c08, reference: c01, relation: in, negated: true, avoid: [c09]}
  - id: d3-233
    scene: scenes/fresh3_containers.yaml
    voice: precise
    tags: [relation, under, stack]
    holding: null
    context: []
    text: "Pick up the book under the green one."
    expect: {understood: true, command: pick_up, object: c04}
  - id: d3-234
    scene: scenes/fresh3_containers.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "mug"
    expect: {understood: true, command: pick_up, object: c06}
  - id: d3-235
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, row, perspective]
    holding: null
    context: []
    text: "Pick up the fifth block from my left in the row nearest to me."
    expect: {understood: true, command: pick_up, object: r03}
  - id: d3-236
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [ordinal, row, perspective, colour, typo]
    holding: null
    context: []
    text: "3rd green from ur left in the front row"
    expect: {understood: true, command: pick_up, object: r04}
  - id: d3-237
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [ordinal, row, perspective, colour]
    holding: null
    context: []
    text: "In the back row, take the second red block from my right."
    expect: {understood: true, command: pick_up, object: r09}
  - id: d3-238
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [superlative, row, perspective, colour]
    holding: null
    context: []
    text: "Um, so in the row that's closer to you, there are a bunch of reds; I want the one that's the furthest over to your right."
    expect: {understood: true, command: pick_up, object: r13}
  - id: d3-239
    scene: scenes/clutter_rows.yaml
    voice: terse
    tags: [colour, perspective]
    holding: null
    context: []
    text: "yellow on my left"
    expect: {understood: true, command: pick_up, object: r15}
  - id: d3-240
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [superlative, relation, row, colour, perspective]
    holding: null
    context: []
    text: "From the back row, pick the green block closest to the yellow block on your left."
    expect: {understood: true, command: pick_up, object: r10}
  - id: d3-241
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [relation, in_front_of, perspective, row]
    holding: null
    context: []
    text: "Pick up the front-row block right in front of the yellow one on my right, in front from my side."
    expect: {understood: true, command: pick_up, object: r02}
  - id: d3-242
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [region, row, perspective, colour]
    holding: null
    context: []
    text: "Could you take the green block at the very end of the front row, on your right?"
    expect: {understood: true, command: pick_up, object: r07}
  - id: d3-243
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [row, colour, perspective]
    holding: null
    context: []
    text: "Of the two red blocks in the front row, pick the one on my left."
    expect: {understood: true, command: pick_up, object: r05}
  - id: d3-244
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [ordinal, row, perspective, typo]
    holding: null
    context: []
    text: "6th block frm my left, front row"
    expect: {understood: true, command: pick_up, object: r02}
  - id: d3-245
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [ordinal, row, abstain]
    holding: null
    context: []
    text: "Pick up the eighth block from my left in the front row."
    expect: {understood: false}
  - id: d3-246
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [between, colour, row, ambiguous]
    holding: null
    context: []
    text: "Pick up the red block between two green blocks in the front row."
    expect: {ambiguous: true}
  - id: d3-247
    scene: scenes/clutter_rows.yaml
    voice: terse
    tags: [between, colour, row, ambiguous]
    holding: null
    context: []
    text: "back row, green between two reds"
    expect: {ambiguous: true}
  - id: d3-248
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [pair, row, region]
    holding: null
    context: []
    text: "At the end of the back row there are two reds sitting side by side. Out of that pair, grab the one that's more towards the middle."
    expect: {understood: true, command: pick_up, object: r09}
  - id: d3-249
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [colour, ambiguous]
    holding: null
    context: []
    text: "Pick up the yellow block."
    expect: {ambiguous: true}
  - id: d3-250
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the blue block."
    expect: {understood: false}
  - id: d3-251
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, row, perspective, colour]
    holding: null
    context: []
    text: "In the front row, count the green blocks from your left and take the fifth one."
    expect: {understood: true, command: pick_up, object: r07}
  - id: d3-252
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, row, perspective]
    holding: null
    context: []
    text: "Back row, fourth block counting from your right."
    expect: {understood: true, command: pick_up, object: r10}
  - id: d3-253
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [placement, between]
    holding: r14
    context: []
    text: "Put it between the two rows."
    expect: {understood: true, command: place, object: r14, relation: between}
  - id: d3-254
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [placement, relation, next_to]
    holding: r11
    context: []
    text: "Put it next to the yellow block on your left."
    expect: {understood: true, command: place, object: r11, reference: r14, relation: next_to}
  - id: d3-255
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [move, distance, perspective]
    holding: r04
    context: []
    text: "move it 5 cm twards me"
    expect: {understood: true, command: move, object: r04, direction: forward, distance_m: 0.05}
  - id: d3-256
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [move, perspective]
    holding: r12
    context: []
    text: "Move it a bit to your left."
    expect: {understood: true, command: move, object: r12, direction: left}
  - id: d3-257
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [conversation, correction, ordinal]
    holding: null
    context: ["Pick up the third block from my left in the back row."]
    text: "No, I meant from your left."
    expect: {understood: true, command: pick_up, object: r10}
  - id: d3-258
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [pick_and_place, relation, perspective]
    holding: null
    context: []
    text: "Would you please pick up the yellow block on your right and put it in front of the middle green block of the front row, in front from my side?"
    expect: {object: r15, reference: r04, relation: in_front_of, perspective: speaker}
  - id: d3-259
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [negation, ordinal]
    holding: null
    context: []
    text: "Pick up a red block from the back row, but not one of the two at the end on your left."
    expect: {understood: true, command: pick_up, negated: true, avoid: [r08, r09]}
  - id: d3-260
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [one_of, colour]
    holding: null
    context: []
    text: "Could you pick up one of the yellow blocks? Either is fine."
    expect: {understood: true, ambiguous: false}
  - id: d3-261
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [row, region]
    holding: null
    context: []
    text: "Pick up the middle block of the row nearest me."
    expect: {understood: true, command: pick_up, object: r04}
  - id: d3-262
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [superlative, relation, row, colour, perspective]
    holding: null
    context: []
    text: "In the back row, pick up the red block closest to the yellow block on my left."
    expect: {understood: true, command: pick_up, object: r13}
  - id: d3-263
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [superlative, relation, row, colour]
    holding: null
    context: []
    text: "There are two rows; in the one by me, the block in the middle is green, right? Please take the red block that's closest to that one."
    expect: {understood: true, command: pick_up, object: r05}
  - id: d3-264
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [one_of, row, region]
    holding: null
    context: []
    text: "Could you take one of the green blocks at either end of the front row?"
    expect: {understood: true, ambiguous: false}
  - id: d3-265
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [row, region, perspective]
    holding: null
    context: []
    text: "Pick up the block at the end of the back row on my right."
    expect: {understood: true, command: pick_up, object: r08}
  - id: d3-266
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [relation, 'on', colour]
    holding: null
    context: []
    text: "blue on the plate"
    expect: {understood: true, command: pick_up, object: k07}
  - id: d3-267
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [relation, next_to, colour]
    holding: null
    context: []
    text: "Pick up the red block next to the cup."
    expect: {understood: true, command: pick_up, object: k03}
  - id: d3-268
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [superlative, perspective, colour, typo]
    holding: null
    context: []
    text: "red block closest to me plz"
    expect: {understood: true, command: pick_up, object: k04}
  - id: d3-269
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [relation, right_of, perspective, colour]
    holding: null
    context: []
    text: "Pick up the green block to the right of the plate, from my point of view."
    expect: {understood: true, command: pick_up, object: k10}
  - id: d3-270
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [relation, left_of, perspective, colour]
    holding: null
    context: []
    text: "Take the blue block to the left of the bowl, my left."
    expect: {understood: true, command: pick_up, object: k08}
  - id: d3-271
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Pick up the second green block from my right."
    expect: {understood: true, command: pick_up, object: k11}
  - id: d3-272
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Pick up the third red block counting from your left."
    expect: {understood: true, command: pick_up, object: k04}
  - id: d3-273
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Could you pass me the blue block closest to you, please?"
    expect: {understood: true, command: pick_up, object: k05}
  - id: d3-274
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [relative_clause, 'on', negation]
    holding: null
    context: []
    text: "Okay, there are four blue blocks. I want the one that is not sitting on the plate and is farthest from you, thanks."
    expect: {understood: true, command: pick_up, object: k08}
  - id: d3-275
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [category]
    holding: null
    context: []
    text: "Pick up the bowl."
    expect: {understood: true, command: pick_up, object: bowl}
  - id: d3-276
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [category, colour]
    holding: null
    context: []
    text: "white cup"
    expect: {understood: true, command: pick_up, object: cup}
  - id: d3-277
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the yellow block."
    expect: {understood: false}
  - id: d3-278
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [category, abstain]
    holding: null
    context: []
    text: "Pick up the bottle."
    expect: {understood: false}
  - id: d3-279
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [colour, ambiguous]
    holding: null
    context: []
    text: "Pick up the green block."
    expect: {ambiguous: true}
  - id: d3-280
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [placement, in]
    holding: k02
    context: []
    text: "Put it in the bowl."
    expect: {understood: true, command: place, object: k02, reference: bowl, relation: in}
  - id: d3-281
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [placement, 'on']
    holding: k06
    context: []
    text: "Set it on the plate next to the blue one."
    expect: {understood: true, command: place, object: k06, reference: plate, relation: 'on'}
  - id: d3-282
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [placement, relation, perspective, distance]
    holding: k11
    context: []
    text: "Place it 8 cm behind the cup, behind as seen from you."
    expect: {understood: true, command: place, object: k11, reference: cup, relation: behind, perspective: robot, distance_m: 0.08}
  - id: d3-283
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [negation, placement]
    holding: k01
    context: []
    text: "dont put it on the plate"
    expect: {understood: true, negated: true, avoid: [plate]}
  - id: d3-284
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [move, distance]
    holding: k04
    context: []
    text: "Move it ten centimetres to the right, your right."
    expect: {understood: true, command: move, object: k04, direction: right, distance_m: 0.1}
  - id: d3-285
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["Pick up the red block next to the cup."]
    text: "No, the blue one on the plate."
    expect: {understood: true, command: pick_up, object: k07}
  - id: d3-286
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [pick_and_place, in, relation]
    holding: null
    context: []
    text: "So what I'd like is for you to take the blue block off the plate and drop it in the bowl over there on my left."
    expect: {object: k07, reference: bowl, relation: in}
  - id: d3-287
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [speed, release]
    holding: k09
    context: []
    text: "Put it down slowly and let go."
    expect: {understood: true, object: k09, speed: slow}
  - id: d3-288
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [between, colour]
    holding: null
    context: []
    text: "Pick up the red block between the plate and the cup."
    expect: {understood: true, command: pick_up, object: k02}
  - id: d3-289
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [region, superlative, perspective, colour, typo]
    holding: null
    context: []
    text: "the green block in the corner on ur right, the one near u"
    expect: {understood: true, command: pick_up, object: k09}
  - id: d3-290
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [conversation, placement, 'on', speed]
    holding: k02
    context: ["Pick up the red block between the plate and the cup."]
    text: "And now, if you don't mind, pop it on the plate, right next to the blue block that's already there, but slowly."
    expect: {understood: true, command: place, object: k02, reference: plate, relation: 'on', speed: slow}
  - id: d3-291
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [lone, colour]
    holding: null
    context: []
    text: "the lone green block"
    expect: {understood: true, command: pick_up, object: g05}
  - id: d3-292
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [lone, colour]
    holding: null
    context: []
    text: "Pick up the yellow block that's on its own."
    expect: {understood: true, command: pick_up, object: g08}
  - id: d3-293
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [surrounded, colour]
    holding: null
    context: []
    text: "Pick up the blue block surrounded by red blocks."
    expect: {understood: true, command: pick_up, object: g09}
  - id: d3-294
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [negation, surrounded, colour]
    holding: null
    context: []
    text: "Pick up the blue block that is not surrounded by red blocks."
    expect: {understood: true, command: pick_up, object: g14}
  - id: d3-295
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [relation, 'on', colour]
    holding: null
    context: []
    text: "Pick up the orange block on the book."
    expect: {understood: true, command: pick_up, object: g16}
  - id: d3-296
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [category, colour]
    holding: null
    context: []
    text: "orange cup"
    expect: {understood: true, command: pick_up, object: g17}
  - id: d3-297
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [pair, perspective, colour]
    holding: null
    context: []
    text: "Of the pair of yellow blocks, take the one on my right."
    expect: {understood: true, command: pick_up, object: g07}
  - id: d3-298
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [pair, perspective, colour, typo]
    holding: null
    context: []
    text: "the 2 yellows together, the one on ur right"
    expect: {understood: true, command: pick_up, object: g06}
  - id: d3-299
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [cluster, superlative, perspective]
    holding: null
    context: []
    text: "There's a little clump of four green blocks. From that clump, I'd like the one that's closest to me and on my left side of it."
    expect: {understood: true, command: pick_up, object: g02}
  - id: d3-300
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [cluster, map_words, unattributed_perspective]
    holding: null
    context: []
    text: "In the group of four greens, pick up the top right one."
    expect: {understood: true, command: pick_up, object: g03}
  - id: d3-301
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [relation, negation, surrounded, colour]
    holding: null
    context: []
    text: "Pick up the red block that isn't part of the ring around the blue one."
    expect: {understood: true, command: pick_up, object: g18}
  - id: d3-302
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [relation, in_front_of, perspective, colour]
    holding: null
    context: []
    text: "Take the red block that is directly in front of the blue one in the middle, in front from my side."
    expect: {understood: true, command: pick_up, object: g13}
  - id: d3-303
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [between, colour, perspective]
    holding: null
    context: []
    text: "Pick up the red block between the surrounded blue block and you."
    expect: {understood: true, command: pick_up, object: g12}
  - id: d3-304
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [relation, left_of, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block just to the left of the surrounded blue one, on my left."
    expect: {understood: true, command: pick_up, object: g11}
  - id: d3-305
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [touching, pair]
    holding: null
    context: []
    text: "Could you please pick up one of the two yellow blocks that are touching each other?"
    expect: {understood: true, ambiguous: false}
  - id: d3-306
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the purple block."
    expect: {understood: false}
  - id: d3-307
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [category, abstain]
    holding: null
    context: []
    text: "Pick up the bowl."
    expect: {understood: false}
  - id: d3-308
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [colour, ambiguous]
    holding: null
    context: []
    text: "Pick up the blue block."
    expect: {ambiguous: true}
  - id: d3-309
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [placement, 'on']
    holding: g05
    context: []
    text: "Put it on the book."
    expect: {understood: true, command: place, object: g05, reference: g15, relation: 'on'}
  - id: d3-310
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [placement, near]
    holding: g08
    context: []
    text: "put it near the orange cup"
    expect: {understood: true, command: place, object: g08, reference: g17, relation: near}
  - id: d3-311
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [conversation, correction, lone]
    holding: null
    context: ["Pick up the lone yellow block."]
    text: "No, I meant the lone green one."
    expect: {understood: true, command: pick_up, object: g05}
  - id: d3-312
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [long, pick_and_place, cluster, 'on']
    holding: null
    context: []
    text: "Okay, here's a little job. In that clump of four green blocks over on my right, take whichever one is closest to you and on your right, and put it on the book with the orange block, next to the orange block."
    expect: {object: g01, reference: g15, relation: 'on'}
  - id: d3-313
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [surrounded, group]
    holding: null
    context: []
    text: "You see the little ring of red blocks? Grab the block in the middle of them."
    expect: {understood: true, command: pick_up, object: g09}
  - id: d3-314
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [superlative, cluster, colour]
    holding: null
    context: []
    text: "Pick up the green block farthest from the cluster of greens."
    expect: {understood: true, command: pick_up, object: g05}
  - id: d3-315
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block closest to me."
    expect: {understood: true, command: pick_up, object: g18}
  - id: d3-316
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [lone, relation, colour, typo]
    holding: null
    context: []
    text: "grab the yelow block far from the other yellows"
    expect: {understood: true, command: pick_up, object: g08}
  - id: d3-317
    scene: scenes/simple_kitchen.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "mug"
    expect: {understood: true, command: pick_up, object: mug}
  - id: d3-318
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [category, negation, colour]
    holding: null
    context: []
    text: "Could you hand me the green thing that isn't the bottle?"
    expect: {understood: true, command: pick_up, object: green_block}
  - id: d3-319
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [category, colour]
    holding: null
    context: []
    text: "Pick up the red mug."
    expect: {understood: true, command: pick_up, object: mug}
  - id: d3-320
    scene: scenes/simple_kitchen.yaml
    voice: careless
    tags: [category, typo]
    holding: null
    context: []
    text: "grab the botle"
    expect: {understood: true, command: pick_up, object: bottle}
  - id: d3-321
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [category, colour, abstain]
    holding: null
    context: []
    text: "Pick up the blue mug."
    expect: {understood: false}
  - id: d3-322
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [placement, in]
    holding: green_block
    context: []
    text: "Put it in the bowl."
    expect: {understood: true, command: place, object: green_block, reference: bowl, relation: in}
  - id: d3-323
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [placement, 'on']
    holding: green_block
    context: []
    text: "Put it on the plate."
    expect: {understood: true, command: place, object: green_block, reference: plate, relation: 'on'}
  - id: d3-324
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [placement, away_from]
    holding: green_block
    context: []
    text: "Put it down somewhere away from the person."
    expect: {understood: true, command: place, object: green_block, reference: person, relation: away_from}
  - id: d3-325
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [placement, speed, near]
    holding: bottle
    context: []
    text: "Hey, there's someone standing right there, so take it slow, okay? Put the bottle down near the plate."
    expect: {understood: true, command: place, object: bottle, reference: plate, relation: near, speed: slow}
  - id: d3-326
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [orientation, keep]
    holding: mug
    context: []
    text: "Keep it upright, it has coffee in it."
    expect: {understood: true, command: keep, object: mug, orientation: upright}
  - id: d3-327
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [pick_and_place, 'on', relation]
    holding: null
    context: []
    text: "Pick up the mug and put it on the plate."
    expect: {object: mug, reference: plate, relation: 'on'}
  - id: d3-328
    scene: scenes/simple_kitchen.yaml
    voice: precise
    tags: [placement, relation, perspective, distance]
    holding: mug
    context: []
    text: "Place it 12 centimetres to the right of the bowl, my right."
    expect: {understood: true, command: place, object: mug, reference: bowl, relation: right_of, perspective: speaker, distance_m: 0.12}
  - id: d3-329
    scene: scenes/simple_kitchen.yaml
    voice: terse
    tags: [release]
    holding: mug
    context: []
    text: "let go"
    expect: {understood: true, command: release}
  - id: d3-330
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [conversation, negation]
    holding: green_block
    context: ["Pick up the green block."]
    text: "Wait, don't put it in the bowl, put it on the plate."
    expect: {understood: true, command: place, object: green_block, reference: plate, relation: 'on', negated: true, avoid: [bowl]}
  - id: d3-331
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [nonsense, abstain]
    holding: null
    context: []
    text: "Purple monkey dishwasher."
    expect: {understood: false}
  - id: d3-332
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [category, question]
    holding: null
    context: []
    text: "Is there any way you could hand me the bowl?"
    expect: {understood: true, command: pick_up, object: bowl}
  - id: d3-333
    scene: scenes/simple_kitchen.yaml
    voice: careless
    tags: [away_from, typo]
    holding: bottle
    context: []
    text: "keep the botle away from the person pls"
    expect: {understood: true, object: bottle, reference: person, relation: away_from}
  - id: d3-334
    scene: scenes/simple_desk.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "laptop"
    expect: {understood: true, command: pick_up, object: laptop}
  - id: d3-335
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [category, colour]
    holding: null
    context: []
    text: "Pick up the green can."
    expect: {understood: true, command: pick_up, object: can}
  - id: d3-336
    scene: scenes/simple_desk.yaml
    voice: careless
    tags: [relation, next_to, typo]
    holding: null
    context: []
    text: "the red thing nxt to the cup"
    expect: {understood: true, command: pick_up, object: red_block}
  - id: d3-337
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [category, colour]
    holding: null
    context: []
    text: "Pick up the blue book."
    expect: {understood: true, command: pick_up, object: book}
  - id: d3-338
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [category, abstain]
    holding: null
    context: []
    text: "Pick up the plate."
    expect: {understood: false}
  - id: d3-339
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [placement, 'on']
    holding: red_block
    context: []
    text: "Put it on the book."
    expect: {understood: true, command: place, object: red_block, reference: book, relation: 'on'}
  - id: d3-340
    scene: scenes/simple_desk.yaml
    voice: polite
    tags: [negation, placement, 'on']
    holding: cup
    context: []
    text: "Please don't put it on the laptop."
    expect: {understood: true, negated: true, avoid: [laptop]}
  - id: d3-341
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [negation, placement, 'on']
    holding: red_block
    context: []
    text: "Put it on the book, not on the laptop."
    expect: {understood: true, command: place, object: red_block, reference: book, relation: 'on', negated: true, avoid: [laptop]}
  - id: d3-342
    scene: scenes/simple_desk.yaml
    voice: precise
    tags: [placement, relation, perspective, distance]
    holding: can
    context: []
    text: "Put the can 10 inches in front of the laptop, in front from your side."
    expect: {understood: true, command: place, object: can, reference: laptop, relation: in_front_of, perspective: robot, distance_m: 0.254}
  - id: d3-343
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [move, perspective]
    holding: cup
    context: []
    text: "Move it closer to me."
    expect: {understood: true, command: move, object: cup, direction: forward}
  - id: d3-344
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [pick_and_place, next_to, speed]
    holding: null
    context: []
    text: "Oh, and could you take the cup and set it down next to the green can? Go slowly, it's full."
    expect: {object: cup, reference: can, relation: next_to, speed: slow}
  - id: d3-345
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["Pick up the cup."]
    text: "No, the can."
    expect: {understood: true, command: pick_up, object: can}
  - id: d3-346
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [orientation, placement]
    holding: cup
    context: []
    text: "Put it on the book upside down."
    expect: {understood: true, command: place, object: cup, reference: book, relation: 'on', orientation: upside_down}
  - id: d3-347
    scene: scenes/simple_desk.yaml
    voice: terse
    tags: [stop]
    holding: can
    context: []
    text: "whoa stop"
    expect: {understood: true, command: stop}
  - id: d3-348
    scene: scenes/simple_desk.yaml
    voice: polite
    tags: [category, question]
    holding: null
    context: []
    text: "Would you be so kind as to hand me the can?"
    expect: {understood: true, command: pick_up, object: can}
  - id: d3-349
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [category, perspective]
    holding: null
    context: []
    text: "Pick up the cup on my left."
    expect: {understood: true, command: pick_up, object: white_cup}
  - id: d3-350
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [category, perspective]
    holding: null
    context: []
    text: "Pick up the cup on your left."
    expect: {understood: true, command: pick_up, object: red_cup}
  - id: d3-351
    scene: scenes/simple_cups.yaml
    voice: terse
    tags: [category, ambiguous]
    holding: null
    context: []
    text: "the cup"
    expect: {ambiguous: true}
  - id: d3-352
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [superlative, perspective, category]
    holding: null
    context: []
    text: "Pick up the cup closest to you."
    expect: {understood: true, command: pick_up, object: white_cup}
  - id: d3-353
    scene: scenes/simple_cups.yaml
    voice: careless
    tags: [category, typo]
    holding: null
    context: []
    text: "gimme the can"
    expect: {understood: true, command: pick_up, object: can}
  - id: d3-354
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [relation, next_to, category]
    holding: null
    context: []
    text: "Pick up the cup next to the plate."
    expect: {understood: true, command: pick_up, object: white_cup}
  - id: d3-355
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [category, colour, abstain]
    holding: null
    context: []
    text: "Pick up the green cup."
    expect: {understood: false}
  - id: d3-356
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [placement, 'on']
    holding: red_cup
    context: []
    text: "Put it on the yellow plate."
    expect: {understood: true, command: place, object: red_cup, reference: plate, relation: 'on'}
  - id: d3-357
    scene: scenes/simple_cups.yaml
    voice: polite
    tags: [placement, relation, perspective]
    holding: can
    context: []
    text: "Would you put it behind the plate, behind from where I am?"
    expect: {understood: true, command: place, object: can, reference: plate, relation: behind, perspective: speaker}
  - id: d3-358
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [move, distance]
    holding: white_cup
    context: []
    text: "Move it up 5 cm."
    expect: {understood: true, command: move, object: white_cup, direction: up, distance_m: 0.05}
  - id: d3-359
    scene: scenes/simple_cups.yaml
    voice: chatty
    tags: [conversation, correction]
    holding: null
    context: ["Can you grab the red cup?"]
    text: "Oh sorry, no, the white one."
    expect: {understood: true, command: pick_up, object: white_cup}
  - id: d3-360
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [orientation, keep]
    holding: red_cup
    context: []
    text: "Don't tip it over, keep it upright."
    expect: {understood: true, command: keep, object: red_cup, orientation: upright}
  - id: d3-361
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [placement, between]
    holding: can
    context: []
    text: "Put the can between the two cups."
    expect: {understood: true, command: place, object: can, relation: between}
  - id: d3-362
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [stack, superlative]
    holding: null
    context: []
    text: "Pick up the block on top of the tallest stack."
    expect: {understood: true, command: pick_up, object: s05}
  - id: d3-363
    scene: scenes/fresh_stacks.yaml
    voice: terse
    tags: [stack]
    holding: null
    context: []
    text: "bottom block of the three-high stack"
    expect: {understood: true, command: pick_up, object: s03}
  - id: d3-364
    scene: scenes/fresh_stacks.yaml
    voice: precise
    tags: [stack, colour]
    holding: null
    context: []
    text: "Take the green block in the middle of the stack of three."
    expect: {understood: true, command: pick_up, object: s04}
  - id: d3-365
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [stack, relation, 'on', colour]
    holding: null
    context: []
    text: "Pick up the red block that's on top of a green block."
    expect: {understood: true, command: pick_up, object: s02}
  - id: d3-366
    scene: scenes/fresh_stacks.yaml
    voice: chatty
    tags: [stack, relation, under, superlative, perspective]
    holding: null
    context: []
    text: "Look at the little stack nearest to me, the one with the red block on top. I want the block underneath that red one."
    expect: {understood: true, command: pick_up, object: s06}
  - id: d3-367
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [relation, 'on', colour]
    holding: null
    context: []
    text: "Pick up the blue block sitting on the box."
    expect: {understood: true, command: pick_up, object: s13}
  - id: d3-368
    scene: scenes/fresh_stacks.yaml
    voice: careless
    tags: [lone, colour, typo]
    holding: null
    context: []
    text: "the red block thats by itself"
    expect: {understood: true, command: pick_up, object: s10}
  - id: d3-369
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [lone, colour]
    holding: null
    context: []
    text: "Pick up the green block that isn't in a stack."
    expect: {understood: true, command: pick_up, object: s08}
  - id: d3-370
    scene: scenes/fresh_stacks.yaml
    voice: polite
    tags: [stack, perspective]
    holding: null
    context: []
    text: "Could you take the top block off the two-high stack on my left?"
    expect: {understood: true, command: pick_up, object: s07}
  - id: d3-371
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [stack, perspective]
    holding: null
    context: []
    text: "Pick up the bottom block of the two-block stack on your left."
    expect: {understood: true, command: pick_up, object: s01}
  - id: d3-372
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block closest to me."
    expect: {understood: true, command: pick_up, object: s10}
  - id: d3-373
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [stack, relation, colour, ambiguous]
    holding: null
    context: []
    text: "Pick up the block on top of the green block."
    expect: {ambiguous: true}
  - id: d3-374
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [stack, ordinal, abstain]
    holding: null
    context: []
    text: "Pick up the fourth block of the tallest stack."
    expect: {understood: false}
  - id: d3-375
    scene: scenes/fresh_stacks.yaml
    voice: terse
    tags: [colour, abstain]
    holding: null
    context: []
    text: "yellow block"
    expect: {understood: false}
  - id: d3-376
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [placement, 'on']
    holding: s10
    context: []
    text: "Put it on the plate."
    expect: {understood: true, command: place, object: s10, reference: s11, relation: 'on'}
  - id: d3-377
    scene: scenes/fresh_stacks.yaml
    voice: precise
    tags: [placement, 'on', stack, lone]
    holding: s09
    context: []
    text: "Stack it on top of the green block that's standing by itself."
    expect: {understood: true, command: place, object: s09, reference: s08, relation: 'on'}
  - id: d3-378
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [move, distance]
    holding: s05
    context: []
    text: "Lift it up ten centimetres."
    expect: {understood: true, command: move, object: s05, direction: up, distance_m: 0.1}
  - id: d3-379
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [conversation, correction, stack]
    holding: null
    context: ["Pick up the block on top of the tallest stack."]
    text: "No, the one at the bottom of it."
    expect: {understood: true, command: pick_up, object: s03}
  - id: d3-380
    scene: scenes/fresh_stacks.yaml
    voice: chatty
    tags: [long, pick_and_place, 'on', negation]
    holding: null
    context: []
    text: "Okay, so in front of you there's a brown box with a blue block on it, and a few stacks of blocks. I don't want anything from the stacks. I'd like the blue block that's sitting on the box, and then please put it on the white plate, gently."
    expect: {object: s13, reference: s11, relation: 'on'}
  - id: d3-381
    scene: scenes/fresh_stacks.yaml
    voice: polite
    tags: [negation, placement, next_to, lone]
    holding: s02
    context: []
    text: "Would you mind not dropping it on the plate? Put it next to the lone red block instead."
    expect: {understood: true, command: place, object: s02, reference: s10, relation: next_to, negated: true, avoid: [s11]}
