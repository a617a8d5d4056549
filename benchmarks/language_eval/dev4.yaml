# dev4.yaml: a fourth dev set of the human-style language evaluation (issue 10): 327 commands over
# 15 scenes (221 of them on the six cluttered scenes), in the item format of README.md.
#
# How it was made: by hand, by one helper session ("fresh4") of the fourteenth session, on 2026-12-17, under
# the calibration set's rules. That session read only benchmarks/language_eval/README.md and check_items.py,
# the twelve original scene files (scenes/clutter_*.yaml, scenes/simple_*.yaml), the three scenarios used by
# path (pick_second_green_from_your_right, put_cube_dont_put_on_laptop, put_cup_upright),
# dgg_drake/scenario.py and dgg_drake/vocabulary.py. It did not open anything under dgg_drake/grounding/,
# any test (beyond a grep for the literal "dev3" to list this file next to dev3.yaml),
# benchmarks/bench_grounding.py (same grep), docs/, the other item files (dev, dev2, dev3, test,
# calibration) or other helpers' scratch directories, and it grounded no item (no Grounder, no
# `dgg-drake ground`, no benchmark run). No fresh_* or fresh3_* scene is used and no scene was made.
#
# Every command and every expectation was written by hand. The objects behind the expectations were worked
# out from the scene geometry with a scratch script outside the repository (positions, 3-D distance to the
# speaker at (1.6, 0, 1.6) for "me", to the robot base for "you", left/right in both frames, sizes,
# neighbours, what rests on what), and checked a second time by a separate script that re-reads the scene
# YAML directly and recomputes the object of every ordinal, superlative, relation, size and group item
# (185 items), also flagging near-ties (none left). Only fields the writer was sure of are in `expect`;
# commands that could reasonably mean two objects are either ambiguous items or were rewritten.
#
# About two thirds are what people say that is hard: conversations and corrections with `context`, negative
# selection, groups (lone, pair, cluster, row, only, one of, surrounded, middle of three), chatty set-ups
# and long instructions (30-70 words), polite/question forms and careless typing. 31 items should not be
# acted on (understood: false, or ambiguous: true); a few "one of"/"whichever" items have ambiguous: false.
# Directions of moves are in the robot's frame (the speaker's left is the robot's right).
items:
  - id: d4-001
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [setup_sentence, long, group, row, ordinal]
    holding: null
    context: []
    text: "So there are three rows of blocks on the table. Look at the row right in front of me, the one closest to me. The block in the middle of that row, could you grab that one?"
    expect: {command: pick_up, object: b13}
  - id: d4-002
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [conversation, correction, row]
    holding: null
    context: ["pick up the yellow block closest to me"]
    text: "no no, the other yellow one. the one in the middle row"
    expect: {command: pick_up, object: b07}
  - id: d4-003
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [conversation, correction, row]
    holding: null
    context: ["grab the red block on my far left"]
    text: "sorry, wrong one! I meant the red one in the middle row"
    expect: {command: pick_up, object: b08}
  - id: d4-004
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [negation_select, row]
    holding: null
    context: []
    text: "Pick up a blue block, but not one sitting at either end of a row."
    expect: {command: pick_up, object: b03}
  - id: d4-005
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "the green block closest to you"
    expect: {command: pick_up, object: b02}
  - id: d4-006
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [ordinal, perspective, row]
    holding: null
    context: []
    text: "In the middle row, take the third block counting from my right."
    expect: {command: pick_up, object: b08}
  - id: d4-007
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "second blue from your left"
    expect: {command: pick_up, object: b03}
  - id: d4-008
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [placement, relation, superlative, perspective]
    holding: b12
    context: []
    text: "Put it next to the blue block on my far right."
    expect: {command: place, object: b12, reference: b11, relation: next_to}
  - id: d4-009
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [question, superlative]
    holding: null
    context: []
    text: "could you please hand me the yellow block that is closest to me?"
    expect: {command: pick_up, object: b14}
  - id: d4-010
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [perspective, row]
    holding: null
    context: []
    text: "grab teh red blok in the back row on ur left"
    expect: {command: pick_up, object: b01}
  - id: d4-011
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "Pick up the purple block."
    expect: {understood: false}
  - id: d4-012
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [ambiguous, row]
    holding: null
    context: []
    text: "pick up the green block in the middle row"
    expect: {ambiguous: true}
  - id: d4-013
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [one_of, group]
    holding: null
    context: []
    text: "just grab one of the yellow blocks, whichever, I really do not mind"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-014
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [long, setup_sentence, perspective, hedge]
    holding: null
    context: []
    text: "Okay, I'm trying to sort these by colour and I've decided the reds go first. There's a red one kind of hiding near the middle of the table, in the middle row, a little to my left of centre. Could you pick that one up for me? Thanks."
    expect: {command: pick_up, object: b08}
  - id: d4-015
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [conversation, placement, relation, perspective, row]
    holding: b10
    context: ["pick up the blue block at the far left end of the middle row"]
    text: "And put it to the right of the green block in the front row, my right."
    expect: {command: place, object: b10, reference: b13, relation: right_of, perspective: speaker}
  - id: d4-016
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [move, distance, perspective, superlative]
    holding: null
    context: []
    text: "slide the yellow block closest to me about 5 cm to my left"
    expect: {command: move, object: b14, direction: right, distance_m: 0.05}
  - id: d4-017
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [conversation, correction, move, distance]
    holding: null
    context: ["move the red block closest to me 10 cm toward you"]
    text: "a bit more. another 5 cm toward you"
    expect: {command: move, object: b12, direction: back, distance_m: 0.05}
  - id: d4-018
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [group, pair, relation]
    holding: null
    context: []
    text: "There are two blocks touching each other in the middle row. Take the yellow one of that pair."
    expect: {command: pick_up, object: b07}
  - id: d4-019
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [relation]
    holding: null
    context: []
    text: "pick up the green one that is touching the yellow one"
    expect: {command: pick_up, object: b06}
  - id: d4-020
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [stop]
    holding: null
    context: []
    text: "stop stop stop"
    expect: {command: stop}
  - id: d4-021
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [question, superlative, perspective]
    holding: null
    context: []
    text: "Which red block is farthest from you? Pick that one up."
    expect: {command: pick_up, object: b12}
  - id: d4-022
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [negation_select, one_of]
    holding: null
    context: []
    text: "get me a yellow block, any of them except the one in the front row"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-023
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [placement, speed]
    holding: b03
    context: []
    text: "put it on the table, slowly please"
    expect: {command: place, object: b03, reference: table, relation: 'on', speed: slow}
  - id: d4-024
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [conversation, correction, perspective]
    holding: null
    context: ["pick up the green block nearest to me"]
    text: "not that 1, the red 1 next to it on my right"
    expect: {command: pick_up, object: b12}
  - id: d4-025
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [long, self_correction, row, ordinal, perspective]
    holding: null
    context: []
    text: "Let me think... the back row, the one right in front of you, has five blocks. Count from my left: red, yellow, blue, no wait, I want the fourth one, the green one. Yes, that green one, pick it up."
    expect: {command: pick_up, object: b02}
  - id: d4-026
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [negation_select, superlative]
    holding: null
    context: []
    text: "If you could, take the blue block closest to me that is not in the front row."
    expect: {command: pick_up, object: b10}
  - id: d4-027
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [conversation, placement, relation]
    holding: b15
    context: ["pick up the blue block on my left in the front row"]
    text: "and set it down beside the yellow one at the back"
    expect: {command: place, object: b15, reference: b04, relation: next_to}
  - id: d4-028
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [conversation, correction, relation]
    holding: null
    context: ["grab the yellow block in the back row"]
    text: "ugh, no, the blue one beside it"
    expect: {command: pick_up, object: b03}
  - id: d4-029
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [conversation, placement, relation, row]
    holding: b01
    context: ["pick up the red block on your left in the back row"]
    text: "now put it next to the other red one in that row"
    expect: {command: place, object: b01, reference: b05, relation: next_to}
  - id: d4-030
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [conversation, correction, move, distance, perspective]
    holding: null
    context: ["pick up the green block closest to me", "put it on the table 10 cm to my left"]
    text: "a bit further to my left, maybe 5 more centimetres"
    expect: {command: move, object: b13, direction: right, distance_m: 0.05}
  - id: d4-031
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [negation_select, row]
    holding: null
    context: []
    text: "The green block that is in neither the middle row nor the front row."
    expect: {command: pick_up, object: b02}
  - id: d4-032
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [negation_select, row]
    holding: null
    context: []
    text: "a red block, but not the one in the front row and not either of the ones at the back"
    expect: {command: pick_up, object: b08}
  - id: d4-033
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [group, pair, row]
    holding: null
    context: []
    text: "in the middle row, the two blocks that are touching, give me the green one"
    expect: {command: pick_up, object: b06}
  - id: d4-034
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [long, setup_sentence, reason, row, group]
    holding: null
    context: []
    text: "I'm doing a colour game with my nephew and he picked yellow. There are three yellow blocks, I think, one in each row. He wants the one in the row farthest from me, the one right by you. Could you pick that up and hold it up for him?"
    expect: {command: pick_up, object: b04}
  - id: d4-035
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [row]
    holding: null
    context: []
    text: "Sorry to bother you, could you pick up the red block in the front row?"
    expect: {command: pick_up, object: b12}
  - id: d4-036
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [long, self_correction, negation_select, perspective, row]
    holding: null
    context: []
    text: "Hm, where is it... okay, I see it. There's a blue block at the front on my left, right near my edge of the table. Not the one in the middle row, the front one. Grab it, please."
    expect: {command: pick_up, object: b15}
  - id: d4-037
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [long, setup_sentence, aside, row, perspective]
    holding: null
    context: []
    text: "Okay, bear with me, this is a bit of a weird one. My son set these up in three rows for a game and now he wants exactly one block moved. It's in the row closest to you, the back one from where I'm sitting, and it's the red one on my right-hand side of that row, right at the end. Can you pick that one up for me?"
    expect: {command: pick_up, object: b01}
  - id: d4-038
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [group, lone]
    holding: null
    context: []
    text: "pick up the lone green block"
    expect: {command: pick_up, object: g05}
  - id: d4-039
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [group, surrounded]
    holding: null
    context: []
    text: "Pick up the blue block that is surrounded by red ones."
    expect: {command: pick_up, object: g09}
  - id: d4-040
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [group, lone]
    holding: null
    context: []
    text: "the yellow block that is just sitting on its own over there, grab that"
    expect: {command: pick_up, object: g08}
  - id: d4-041
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [group, pair, perspective]
    holding: null
    context: []
    text: "Of the two yellow blocks sitting together, take the one on my right."
    expect: {command: pick_up, object: g07}
  - id: d4-042
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [relation]
    holding: null
    context: []
    text: "orange block on the book"
    expect: {command: pick_up, object: g16}
  - id: d4-043
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [superlative]
    holding: null
    context: []
    text: "grab the red block nearest to me"
    expect: {command: pick_up, object: g18}
  - id: d4-044
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [ambiguous, group, cluster]
    holding: null
    context: []
    text: "pick up the green block in the cluster"
    expect: {ambiguous: true}
  - id: d4-045
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [one_of, group, cluster]
    holding: null
    context: []
    text: "take any block from the green bunch, doesnt matter which"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-046
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [group, cluster, perspective]
    holding: null
    context: []
    text: "In the group of four green ones, pick the one at the back on your left."
    expect: {command: pick_up, object: g03}
  - id: d4-047
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [negation_select, group, surrounded]
    holding: null
    context: []
    text: "I want the red block that is not part of the ring around the blue one."
    expect: {command: pick_up, object: g18}
  - id: d4-048
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [negation_select, group]
    holding: null
    context: []
    text: "the blue block that isnt surrounded"
    expect: {command: pick_up, object: g14}
  - id: d4-049
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [conversation, lone, perspective]
    holding: null
    context: ["pick up the yellow block"]
    text: "the lonely one, on my left"
    expect: {command: pick_up, object: g08}
  - id: d4-050
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [conversation, correction, relation, perspective]
    holding: null
    context: ["grab the red block just in front of the blue block in the middle of the reds"]
    text: "no, the one behind it, on your side"
    expect: {command: pick_up, object: g12}
  - id: d4-051
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [conversation, placement, relation, lone]
    holding: g17
    context: ["pick up the orange cup"]
    text: "put it next to the lone green block"
    expect: {command: place, object: g17, reference: g05, relation: next_to}
  - id: d4-052
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [long, setup_sentence, group, cluster, lone, negation_select]
    holding: null
    context: []
    text: "Right, so on your left there's a little square of four green blocks all packed together, and over on the other side there's one green block by itself. I don't want any of the packed ones. Could you pick up the one that's by itself?"
    expect: {command: pick_up, object: g05}
  - id: d4-053
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [question, relation]
    holding: null
    context: []
    text: "would you mind taking the block off the book for me?"
    expect: {command: pick_up, object: g16}
  - id: d4-054
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [conversation, put_back]
    holding: g16
    context: ["pick up the orange block on the book"]
    text: "hmm, actually, put it back"
    expect: {command: place, object: g16}
  - id: d4-055
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Take the second red block from your left."
    expect: {command: pick_up, object: g10}
  - id: d4-056
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "pick up the green ball"
    expect: {understood: false}
  - id: d4-057
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [ambiguous, relation]
    holding: null
    context: []
    text: "pick up the red block next to the blue one"
    expect: {ambiguous: true}
  - id: d4-058
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [move, distance, lone]
    holding: null
    context: []
    text: "nudge the lone yellow block 10 centimetres away from me"
    expect: {command: move, object: g08, direction: back, distance_m: 0.1}
  - id: d4-059
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [lone, typo]
    holding: null
    context: []
    text: "pik up the blu one thats by itsself"
    expect: {command: pick_up, object: g14}
  - id: d4-060
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [only]
    holding: null
    context: []
    text: "Pick up the only cup."
    expect: {command: pick_up, object: g17}
  - id: d4-061
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [conversation, correction, superlative, perspective]
    holding: null
    context: ["pick up the green block closest to you"]
    text: "actually, make that the green block closest to me"
    expect: {command: pick_up, object: g05}
  - id: d4-062
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [conversation, correction, pair, perspective]
    holding: null
    context: ["pick up the yellow block on my left in the pair"]
    text: "hm, not that one. the other half of the pair"
    expect: {command: pick_up, object: g07}
  - id: d4-063
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [placement, relation, pair]
    holding: g14
    context: []
    text: "Could you place it right in front of the two yellow blocks, from where I am standing?"
    expect: {command: place, object: g14, relation: in_front_of, perspective: speaker}
  - id: d4-064
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [long, aside, negation_select, group, surrounded, placement]
    holding: null
    context: []
    text: "The reds around the blue block are fine where they are, leave them. The red one that's off by itself, nearest to me, that's the one that bugs me. Pick it up and, um, put it on the book next to the orange block, if it fits."
    expect: {object: g18, reference: g15, relation: 'on'}
  - id: d4-065
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [only, relation]
    holding: null
    context: []
    text: "the cup. by the reds."
    expect: {command: pick_up, object: g17}
  - id: d4-066
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [conversation, correction, cluster, lone]
    holding: null
    context: ["pick up a green block from the cluster"]
    text: "actually leave the cluster alone, get the lone one instead"
    expect: {command: pick_up, object: g05}
  - id: d4-067
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [conversation, placement, relation]
    holding: g09
    context: ["pick up the blue block that is surrounded by red ones"]
    text: "and put it next to the other blue block"
    expect: {command: place, object: g09, reference: g14, relation: next_to}
  - id: d4-068
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [conversation, put_back]
    holding: g17
    context: ["pick up the orange cup"]
    text: "put it down right where it was"
    expect: {command: place, object: g17}
  - id: d4-069
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [negation_select, surrounded]
    holding: null
    context: []
    text: "any red block except the ones around the blue"
    expect: {command: pick_up, object: g18}
  - id: d4-070
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [negation_select, pair]
    holding: null
    context: []
    text: "the yellow block that is not one of the pair"
    expect: {command: pick_up, object: g08}
  - id: d4-071
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [group, cluster, superlative, perspective]
    holding: null
    context: []
    text: "one of the four green blocks that are bunched together, the one closest to me"
    expect: {command: pick_up, object: g02}
  - id: d4-072
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [group, surrounded, superlative, perspective]
    holding: null
    context: []
    text: "Of the red blocks around the blue one, take the one closest to you."
    expect: {command: pick_up, object: g12}
  - id: d4-073
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [long, setup_sentence, group, surrounded, relation, perspective]
    holding: null
    context: []
    text: "Alright, I know this looks messy. In the middle there's a blue block with red blocks on all four sides, like a little plus sign. I'd like the red one on the side nearest to me, the one between the blue block and me. Just that one, please."
    expect: {command: pick_up, object: g13}
  - id: d4-074
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [relation, typo]
    holding: null
    context: []
    text: "teh orang block on top of the book, grab it"
    expect: {command: pick_up, object: g16}
  - id: d4-075
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [impossible, relation]
    holding: null
    context: []
    text: "pick up the green block on top of the book"
    expect: {understood: false}
  - id: d4-076
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [conversation, placement]
    holding: g18
    context: ["grab the red block closest to me"]
    text: "put it on the book"
    expect: {command: place, object: g18, reference: g15, relation: 'on'}
  - id: d4-077
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [long, setup_sentence, reason, relation, perspective]
    holding: null
    context: []
    text: "So, um, I was going to tidy this myself but my hands are full. There's a book on your left with an orange block sitting on it, and I need the book clear. Could you take the orange block off it and put it right next to the orange cup, which is over on the other side, kind of behind the red blocks from where I stand? Thanks a lot."
    expect: {object: g16, reference: g17, relation: next_to}
  - id: d4-078
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [relation, question]
    holding: null
    context: []
    text: "can I have the red block next to the cup?"
    expect: {command: pick_up, object: k03}
  - id: d4-079
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [relation]
    holding: null
    context: []
    text: "blue block on the plate"
    expect: {command: pick_up, object: k07}
  - id: d4-080
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [negation_select, superlative]
    holding: null
    context: []
    text: "Pick up the red block that is not near the cup and is closest to me."
    expect: {command: pick_up, object: k04}
  - id: d4-081
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [relation, superlative]
    holding: null
    context: []
    text: "grab the green block closest to the bowl"
    expect: {command: pick_up, object: k12}
  - id: d4-082
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [relation]
    holding: null
    context: []
    text: "the blue block by the bowl"
    expect: {command: pick_up, object: k08}
  - id: d4-083
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [placement]
    holding: k03
    context: []
    text: "put it in the bowl"
    expect: {command: place, object: k03, reference: bowl, relation: in}
  - id: d4-084
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [placement, aside]
    holding: k05
    context: []
    text: "put it on the plate, next to the blue one that is already sitting there"
    expect: {command: place, object: k05, reference: plate, relation: 'on'}
  - id: d4-085
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [conversation, correction, superlative]
    holding: null
    context: ["pick up the green block near the plate"]
    text: "no, not that one. the green one nearest to me"
    expect: {command: pick_up, object: k11}
  - id: d4-086
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [conversation, placement, relation, perspective]
    holding: k03
    context: ["pick up the red block closest to the cup"]
    text: "And put it next to the bowl, on the left side of it as I see it."
    expect: {command: place, object: k03, reference: bowl, relation: left_of, perspective: speaker}
  - id: d4-087
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [negation_select, one_of]
    holding: null
    context: []
    text: "any green block is fine, except the one by the plate"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-088
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [negation_select, perspective]
    holding: null
    context: []
    text: "The blue block that is neither on the plate nor by the bowl, the one on my right."
    expect: {command: pick_up, object: k05}
  - id: d4-089
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [placement, distance, perspective]
    holding: k01
    context: []
    text: "Place it 10 cm to the left of the cup, your left."
    expect: {command: place, object: k01, reference: cup, relation: left_of, perspective: robot, distance_m: 0.1}
  - id: d4-090
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [long, setup_sentence, relation]
    holding: null
    context: []
    text: "I'm setting the table, sort of. The plate is on your left side and there's a blue block sitting right on it, which is annoying. Could you take that block off the plate and, I don't know, just hold onto it for now?"
    expect: {command: pick_up, object: k07}
  - id: d4-091
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [ambiguous, perspective]
    holding: null
    context: []
    text: "pick up the green block on my left"
    expect: {ambiguous: true}
  - id: d4-092
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "put the cup inside the laptop"
    expect: {understood: false}
  - id: d4-093
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [question]
    holding: null
    context: []
    text: "Could you grab the cup for me, please?"
    expect: {command: pick_up, object: cup}
  - id: d4-094
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [self_correction, placement]
    holding: k02
    context: []
    text: "put it in the bowl... no wait, the plate. put it on the plate"
    expect: {command: place, object: k02, reference: plate, relation: 'on'}
  - id: d4-095
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the third red block from my left."
    expect: {command: pick_up, object: k02}
  - id: d4-096
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "the blue block farthest from me"
    expect: {command: pick_up, object: k05}
  - id: d4-097
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [move, distance, perspective]
    holding: null
    context: []
    text: "cup, 5 cm to my right"
    expect: {command: move, object: cup, direction: left, distance_m: 0.05}
  - id: d4-098
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [group, pair, superlative, perspective]
    holding: null
    context: []
    text: "those two green blocks on my left that are close together, take the one nearer to me"
    expect: {command: pick_up, object: k12}
  - id: d4-099
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [conversation, correction, placement]
    holding: k01
    context: ["put this on the plate"]
    text: "wait, no, not the plate. in the bowl instead"
    expect: {command: place, object: k01, reference: bowl, relation: in}
  - id: d4-100
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [conversation, relation, typo]
    holding: null
    context: ["pick up a red block"]
    text: "teh one by the cup"
    expect: {command: pick_up, object: k03}
  - id: d4-101
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [long, reason, negation_select, relation]
    holding: null
    context: []
    text: "My kid keeps stacking things on the plate, so I want the plate clear. There's only one block actually on it, the blue one. Leave all the others alone, just take that one off and drop it in the bowl, okay?"
    expect: {object: k07, reference: bowl, relation: in}
  - id: d4-102
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [question, placement, relation]
    holding: k09
    context: []
    text: "Would you put it between the bowl and the plate, please?"
    expect: {command: place, object: k09, relation: between}
  - id: d4-103
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [conversation, correction, relation]
    holding: null
    context: ["pick up the blue block next to the cup"]
    text: "not that one, I mean the one by the bowl"
    expect: {command: pick_up, object: k08}
  - id: d4-104
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [conversation, placement]
    holding: k07
    context: ["take the blue block off the plate"]
    text: "and drop it in the bowl"
    expect: {command: place, object: k07, reference: bowl, relation: in}
  - id: d4-105
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [conversation, put_back]
    holding: null
    context: ["pick up the red block by the cup", "put it on the plate"]
    text: "hmm, no. put it back where it was"
    expect: {object: k03}
  - id: d4-106
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [negation_select, superlative, perspective]
    holding: null
    context: []
    text: "The blue block that is not on the plate, the one closest to me."
    expect: {command: pick_up, object: k08}
  - id: d4-107
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [negation_select, one_of]
    holding: null
    context: []
    text: "any red block except the one by the cup"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-108
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [only, relation]
    holding: null
    context: []
    text: "the only thing on the plate"
    expect: {command: pick_up, object: k07}
  - id: d4-109
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [long, setup_sentence, self_correction, superlative, perspective]
    holding: null
    context: []
    text: "We're going to play a sorting game. Greens go on the plate, reds go in the bowl. Let's start easy: the green block that's closest to me, over on your left... sorry, I mean right in front of me. Put that one on the plate."
    expect: {object: k11, reference: plate, relation: 'on'}
  - id: d4-110
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [question, superlative, perspective, typo]
    holding: null
    context: []
    text: "hey can u pick up the green block thats on the far left, my left, the one furthest from me"
    expect: {command: pick_up, object: k09}
  - id: d4-111
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [perspective]
    holding: null
    context: []
    text: "Could you do me a favour and take the green block on the far right, my right?"
    expect: {command: pick_up, object: k10}
  - id: d4-112
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [bare]
    holding: null
    context: []
    text: "red cup"
    expect: {command: pick_up, object: m01}
  - id: d4-113
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [question]
    holding: null
    context: []
    text: "uh, could you get me the white can?"
    expect: {command: pick_up, object: m06}
  - id: d4-114
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [relation]
    holding: null
    context: []
    text: "grab the blue block next to the blue cup"
    expect: {command: pick_up, object: m10}
  - id: d4-115
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [placement]
    holding: m08
    context: []
    text: "put it in the red bowl"
    expect: {command: place, object: m08, reference: m07, relation: in}
  - id: d4-116
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "the red block closest to me"
    expect: {command: pick_up, object: m11}
  - id: d4-117
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [negation_select, relation]
    holding: null
    context: []
    text: "Pick up the white block that is not by the white can."
    expect: {command: pick_up, object: m09}
  - id: d4-118
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [group, middle_of_three]
    holding: null
    context: []
    text: "of the three cups, hand me the one in the middle"
    expect: {command: pick_up, object: m02}
  - id: d4-119
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [group, middle_of_three]
    holding: null
    context: []
    text: "there are three cans, right? I need the middle one"
    expect: {command: pick_up, object: m05}
  - id: d4-120
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [conversation, correction]
    holding: null
    context: ["pick up the white cup"]
    text: "oh wait, sorry, I meant the blue one"
    expect: {command: pick_up, object: m03}
  - id: d4-121
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [conversation, placement]
    holding: m04
    context: ["grab the red can"]
    text: "put it on the plate"
    expect: {command: place, object: m04, reference: m12, relation: 'on'}
  - id: d4-122
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [ambiguous, perspective]
    holding: null
    context: []
    text: "hand me the white thing on my left"
    expect: {ambiguous: true}
  - id: d4-123
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "Pick up the green can."
    expect: {understood: false}
  - id: d4-124
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [long, reason, aside, relation, perspective]
    holding: null
    context: []
    text: "Okay, so I spilled something near the red bowl earlier and I want to wipe there, so everything around it has to go. Start with the blue block just to your left of the bowl, well, it's sort of between the bowl and the blue cup. Pick that one up."
    expect: {command: pick_up, object: m10}
  - id: d4-125
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [superlative, perspective, typo]
    holding: null
    context: []
    text: "gimme the whte block closest 2 u"
    expect: {command: pick_up, object: m09}
  - id: d4-126
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [placement]
    holding: m13
    context: []
    text: "Would you be so kind as to put this in the bowl?"
    expect: {command: place, object: m13, reference: m07, relation: in}
  - id: d4-127
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [negation_select, superlative]
    holding: null
    context: []
    text: "The blue thing that is neither a cup nor a can and is closest to me."
    expect: {command: pick_up, object: m10}
  - id: d4-128
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "2nd cup from your right"
    expect: {command: pick_up, object: m02}
  - id: d4-129
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "the can on your far left"
    expect: {command: pick_up, object: m04}
  - id: d4-130
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [conversation, relation]
    holding: null
    context: ["pick up the red block"]
    text: "the one near the plate"
    expect: {command: pick_up, object: m11}
  - id: d4-131
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [move, distance, perspective]
    holding: null
    context: []
    text: "push the blue can a little further from me, like 5 cm"
    expect: {command: move, object: m05, direction: back, distance_m: 0.05}
  - id: d4-132
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [one_of]
    holding: null
    context: []
    text: "grab whichever red thing is easiest for you to reach"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-133
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [orientation, placement, reason]
    holding: m02
    context: []
    text: "carry it over to the plate and keep it upright, it's got coffee in it"
    expect: {object: m02, reference: m12, relation: 'on', orientation: upright}
  - id: d4-134
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [negation_select]
    holding: null
    context: []
    text: "the red cup, not the red can"
    expect: {command: pick_up, object: m01}
  - id: d4-135
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [only]
    holding: null
    context: []
    text: "the only bowl"
    expect: {command: pick_up, object: m07}
  - id: d4-136
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [conversation, self_correction, placement]
    holding: m10
    context: ["pick up the blue block closest to me"]
    text: "put it in the bowl. actually no, on the plate"
    expect: {command: place, object: m10, reference: m12, relation: 'on'}
  - id: d4-137
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [long, setup_sentence, relation, perspective]
    holding: null
    context: []
    text: "There's a white plate over on your left, near my edge of the table. Next to it, a bit further toward you, there's a blue can. I'd like that can picked up and put into the red bowl, gently if you can."
    expect: {object: m05, reference: m07, relation: in}
  - id: d4-138
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [question, move, distance, perspective]
    holding: null
    context: []
    text: "Is it possible for you to move the white can 10 cm to your left?"
    expect: {command: move, object: m06, direction: left, distance_m: 0.1}
  - id: d4-139
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [conversation, stop]
    holding: null
    context: ["pick up the red cup"]
    text: "stop, that is the wrong one"
    expect: {command: stop}
  - id: d4-140
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [negation_select, group, perspective]
    holding: null
    context: []
    text: "the blue cup, not the other cups. it's the one on my left"
    expect: {command: pick_up, object: m03}
  - id: d4-141
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [conversation, relation]
    holding: null
    context: ["pick up the white block"]
    text: "the one near the red can"
    expect: {command: pick_up, object: m09}
  - id: d4-142
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [conversation, placement, speed]
    holding: m11
    context: ["pick up the red block near the plate"]
    text: "and put it in the bowl, slowly"
    expect: {command: place, object: m11, reference: m07, relation: in, speed: slow}
  - id: d4-143
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [conversation, correction, negation_select]
    holding: null
    context: ["grab the white can"]
    text: "sorry, the blue can, not the white one"
    expect: {command: pick_up, object: m05}
  - id: d4-144
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [negation_select]
    holding: null
    context: []
    text: "A cup that is neither red nor blue."
    expect: {command: pick_up, object: m02}
  - id: d4-145
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [ambiguous, negation_select, perspective]
    holding: null
    context: []
    text: "the red thing on my right that isn't a cup"
    expect: {ambiguous: true}
  - id: d4-146
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [pair, superlative, perspective]
    holding: null
    context: []
    text: "of the two white blocks, the one further from me"
    expect: {command: pick_up, object: m09}
  - id: d4-147
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [long, setup_sentence, reason, perspective, pick_and_place]
    holding: null
    context: []
    text: "Okay, breakfast cleanup. Everything red is going in the red bowl, one at a time. Let's start with the red cup, it's on your left, over near the back by you. Pick it up and put it in the bowl. Careful, it might still have juice in it."
    expect: {object: m01, reference: m07, relation: in}
  - id: d4-148
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [question, superlative, perspective]
    holding: null
    context: []
    text: "Would you mind grabbing the blue block closest to me?"
    expect: {command: pick_up, object: m10}
  - id: d4-149
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [group, perspective]
    holding: null
    context: []
    text: "Of the three cups lined up near you, the one at your right end."
    expect: {command: pick_up, object: m03}
  - id: d4-150
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, perspective, row]
    holding: null
    context: []
    text: "In the row closest to me, take the third block from my left."
    expect: {command: pick_up, object: r05}
  - id: d4-151
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, perspective, row]
    holding: null
    context: []
    text: "in the row nearer you, the second green from my right"
    expect: {command: pick_up, object: r12}
  - id: d4-152
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [row, perspective]
    holding: null
    context: []
    text: "pick up the red block at the end of your row on your left"
    expect: {command: pick_up, object: r08}
  - id: d4-153
    scene: scenes/clutter_rows.yaml
    voice: terse
    tags: [perspective]
    holding: null
    context: []
    text: "yellow block on my left"
    expect: {command: pick_up, object: r15}
  - id: d4-154
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [row, group, middle]
    holding: null
    context: []
    text: "the middle block of the row on my side"
    expect: {command: pick_up, object: r04}
  - id: d4-155
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [conversation, correction, ordinal, perspective]
    holding: null
    context: ["pick the fourth block from my left in the front row"]
    text: "no, one more to my right"
    expect: {command: pick_up, object: r03}
  - id: d4-156
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["pick up the yellow block on your right"]
    text: "no, the other yellow one"
    expect: {command: pick_up, object: r14}
  - id: d4-157
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [negation_select, one_of, row]
    holding: null
    context: []
    text: "a red block, any red one that is not in the row nearer to you"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-158
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [ambiguous, relation, row]
    holding: null
    context: []
    text: "the green block between two red ones in the row closest to you"
    expect: {ambiguous: true}
  - id: d4-159
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [long, setup_sentence, ordinal, perspective, row]
    holding: null
    context: []
    text: "Two rows, right? The longer one is on my side. Count from my right along that row: green, red, green... I want the third one. Yeah, the third from my right, please pick it."
    expect: {command: pick_up, object: r03}
  - id: d4-160
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [ambiguous, superlative, perspective]
    holding: null
    context: []
    text: "the yellow one closest to you"
    expect: {ambiguous: true}
  - id: d4-161
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [placement, relation, row, perspective]
    holding: r14
    context: []
    text: "put it at the end of the front row on my right, next to the green one there"
    expect: {command: place, object: r14, reference: r01, relation: next_to}
  - id: d4-162
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [placement, distance, relation, perspective, row]
    holding: r15
    context: []
    text: "Put it down 5 cm to my left of the red block on the end of your row on my left."
    expect: {command: place, object: r15, reference: r13, relation: left_of, perspective: speaker, distance_m: 0.05}
  - id: d4-163
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [ordinal, perspective, row, typo]
    holding: null
    context: []
    text: "pick teh 2nd red 1 from ur right in ur row"
    expect: {command: pick_up, object: r11}
  - id: d4-164
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [question, row, perspective]
    holding: null
    context: []
    text: "Can you take the green block on the far right end of the row near me?"
    expect: {command: pick_up, object: r01}
  - id: d4-165
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [impossible, ordinal]
    holding: null
    context: []
    text: "pick up the eighth block from my left in the row nearest you"
    expect: {understood: false}
  - id: d4-166
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [conversation, placement]
    holding: r02
    context: ["pick up the second red from my left in my row"]
    text: "put it between the two yellow blocks"
    expect: {command: place, object: r02, relation: between}
  - id: d4-167
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [move, distance, perspective]
    holding: null
    context: []
    text: "move the yellow block on my right 5 cm to my right"
    expect: {command: move, object: r14, direction: left, distance_m: 0.05}
  - id: d4-168
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [placement, speed, relation, perspective]
    holding: r08
    context: []
    text: "put it on the table slowly, just to my right of the yellow block on my right"
    expect: {command: place, object: r08, reference: r14, relation: right_of, perspective: speaker, speed: slow}
  - id: d4-169
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [negation_select, one_of, row]
    holding: null
    context: []
    text: "any block from the row on my side, except the red ones"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-170
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [ambiguous, negation_select, row]
    holding: null
    context: []
    text: "pick up the red block in your row that is not at either end"
    expect: {ambiguous: true}
  - id: d4-171
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [ordinal, perspective, row]
    holding: null
    context: []
    text: "the second block from my left in your row"
    expect: {command: pick_up, object: r12}
  - id: d4-172
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [long, setup_sentence, hedge, relation, row]
    holding: null
    context: []
    text: "I'm trying to make a pattern, so bear with me. In the row closest to you there's a green block with a red one on each side of it, near the middle, slightly to my right. Take that green one."
    expect: {command: pick_up, object: r10}
  - id: d4-173
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [conversation, placement, row]
    holding: r15
    context: ["pick up the yellow block on my left"]
    text: "good. now put it at the left end of my row, just past the last green one"
    expect: {command: place, object: r15, reference: r07}
  - id: d4-174
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [row, middle, typo]
    holding: null
    context: []
    text: "grn block middle of ur row"
    expect: {command: pick_up, object: r10}
  - id: d4-175
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [conversation, correction, row, perspective]
    holding: null
    context: ["pick up the red block at my far left in my row"]
    text: "nope, I meant the red one at my far left of the OTHER row"
    expect: {command: pick_up, object: r13}
  - id: d4-176
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [conversation, placement, row]
    holding: r01
    context: ["pick up the green block at the right end of my row"]
    text: "put it at the other end"
    expect: {command: place, object: r01}
  - id: d4-177
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [conversation, correction, ordinal, perspective, row]
    holding: null
    context: ["take the second green from my left in my row"]
    text: "oops, I meant from my right"
    expect: {command: pick_up, object: r03}
  - id: d4-178
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [conversation, placement, relation]
    holding: r14
    context: ["pick up the yellow block on my right"]
    text: "and put it next to the other yellow one"
    expect: {command: place, object: r14, reference: r15, relation: next_to}
  - id: d4-179
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [negation_select, row, perspective]
    holding: null
    context: []
    text: "The red block in my row that is not on the right half."
    expect: {command: pick_up, object: r05}
  - id: d4-180
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [impossible, negation_select]
    holding: null
    context: []
    text: "pick up a green block that is not in either row"
    expect: {understood: false}
  - id: d4-181
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [row, middle, group]
    holding: null
    context: []
    text: "Of the two rows, take the red block at the very middle of the shorter one."
    expect: {command: pick_up, object: r11}
  - id: d4-182
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [long, setup_sentence, ordinal, perspective, row, typo]
    holding: null
    context: []
    text: "ok so theres like two rows right. in the one closer to u, from my left its red green red green red red. i want the 3rd one, the red in the middle-ish. grab that"
    expect: {command: pick_up, object: r11}
  - id: d4-183
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [ordinal, perspective, row]
    holding: null
    context: []
    text: "When you get a chance, could you pick up the second green block from your left in the row by you?"
    expect: {command: pick_up, object: r12}
  - id: d4-184
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [long, setup_sentence, ordinal, perspective, row]
    holding: null
    context: []
    text: "Right, so I'm testing whether you can count. In the long row on my side there are seven blocks. Start at my left end and count along towards my right: one, two, three, four, five. Stop at five. That fifth block, whatever colour it is, I'd like you to pick it up and then just hold it there until I tell you what to do next."
    expect: {command: pick_up, object: r03}
  - id: d4-185
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [superlative, size]
    holding: null
    context: []
    text: "the biggest blue block"
    expect: {command: pick_up, object: z03}
  - id: d4-186
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [superlative, size]
    holding: null
    context: []
    text: "smallest blue block"
    expect: {command: pick_up, object: z01}
  - id: d4-187
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [superlative, size]
    holding: null
    context: []
    text: "Pick up the largest red block."
    expect: {command: pick_up, object: z05}
  - id: d4-188
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [size]
    holding: null
    context: []
    text: "can you grab that tiny little red block for me"
    expect: {command: pick_up, object: z04}
  - id: d4-189
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [relation]
    holding: null
    context: []
    text: "the red block on top of the box"
    expect: {command: pick_up, object: z10}
  - id: d4-190
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [placement, size]
    holding: z01
    context: []
    text: "put it on the big box"
    expect: {command: place, object: z01, reference: z07, relation: 'on'}
  - id: d4-191
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [size]
    holding: null
    context: []
    text: "the tall box"
    expect: {command: pick_up, object: z08}
  - id: d4-192
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [conversation, size]
    holding: null
    context: ["pick up the blue block"]
    text: "the big one"
    expect: {command: pick_up, object: z03}
  - id: d4-193
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [conversation, correction, superlative, size]
    holding: null
    context: ["grab the smallest blue block"]
    text: "hmm, actually, the biggest one"
    expect: {command: pick_up, object: z03}
  - id: d4-194
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [negation_select, superlative, size]
    holding: null
    context: []
    text: "A blue block that is neither the smallest nor the biggest: the one closest to me."
    expect: {command: pick_up, object: z11}
  - id: d4-195
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [ambiguous, size]
    holding: null
    context: []
    text: "pick up the medium-sized blue block"
    expect: {ambiguous: true}
  - id: d4-196
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [placement, superlative]
    holding: z05
    context: []
    text: "put it on the plate nearest to me"
    expect: {command: place, object: z05, reference: z13, relation: 'on'}
  - id: d4-197
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [placement, perspective]
    holding: z04
    context: []
    text: "Put it on the plate on my left."
    expect: {command: place, object: z04, reference: z09, relation: 'on'}
  - id: d4-198
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [long, setup_sentence, size, relation, perspective]
    holding: null
    context: []
    text: "See the two brown boxes on your left side? There's a small one with a red block sitting on it and a really tall skinny one. I need that red block, the one on top of the small box, moved over onto the book."
    expect: {object: z10, reference: z12, relation: 'on'}
  - id: d4-199
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [question, only]
    holding: null
    context: []
    text: "please could you pass me the blue book"
    expect: {command: pick_up, object: z12}
  - id: d4-200
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "pick up the green box"
    expect: {understood: false}
  - id: d4-201
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [question, superlative, perspective]
    holding: null
    context: []
    text: "which box is closest to you? grab that one"
    expect: {command: pick_up, object: z06}
  - id: d4-202
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [superlative, size, typo]
    holding: null
    context: []
    text: "grab the bigest red blok"
    expect: {command: pick_up, object: z05}
  - id: d4-203
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [conversation, correction, superlative, size]
    holding: null
    context: ["pick up the biggest box"]
    text: "sorry, no, the smallest box"
    expect: {command: pick_up, object: z06}
  - id: d4-204
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [move, distance, perspective, size]
    holding: null
    context: []
    text: "slide the big box 5 cm to your right"
    expect: {command: move, object: z07, direction: right, distance_m: 0.05}
  - id: d4-205
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [relation, superlative, size]
    holding: null
    context: []
    text: "the blue block next to the biggest blue block"
    expect: {command: pick_up, object: z11}
  - id: d4-206
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [ordinal, size]
    holding: null
    context: []
    text: "Take the second biggest red block."
    expect: {command: pick_up, object: z10}
  - id: d4-207
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [conversation, negation_select, placement]
    holding: z10
    context: ["pick up the red block on the small box"]
    text: "put it on the other plate, not the one on my left"
    expect: {command: place, object: z10, reference: z13, relation: 'on'}
  - id: d4-208
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [long, hedge, setup_sentence, size, perspective]
    holding: null
    context: []
    text: "Hmm, okay, so the blue blocks are all different sizes, which is kind of the point of this one. I want the really tiny one. It's on your left, toward the back, near you. Just pick it up."
    expect: {command: pick_up, object: z01}
  - id: d4-209
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [placement, typo]
    holding: z03
    context: []
    text: "wud u put this on the book"
    expect: {command: place, object: z03, reference: z12, relation: 'on'}
  - id: d4-210
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [conversation, correction, size]
    holding: null
    context: ["pick up the blue block closest to me"]
    text: "not that one, the bigger one next to it"
    expect: {command: pick_up, object: z03}
  - id: d4-211
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [only, relation]
    holding: null
    context: []
    text: "Could you take the block that is sitting on a box, please?"
    expect: {command: pick_up, object: z10}
  - id: d4-212
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [long, reason, negation_select, placement, size]
    holding: null
    context: []
    text: "The tall box wobbles, so don't touch that one. What I want is the big red block, the one on my left next to the plate over there, put on top of the large box in front of me."
    expect: {object: z05, reference: z07, relation: 'on'}
  - id: d4-213
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [conversation, placement, relation]
    holding: z05
    context: ["pick up the big red block"]
    text: "put it on the plate next to it"
    expect: {command: place, object: z05, reference: z09, relation: 'on'}
  - id: d4-214
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [conversation, correction, size]
    holding: null
    context: ["pick up the blue book"]
    text: "no wait, the big blue block instead"
    expect: {command: pick_up, object: z03}
  - id: d4-215
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [negation_select, size]
    holding: null
    context: []
    text: "the red block that isn't on the box, the bigger one"
    expect: {command: pick_up, object: z05}
  - id: d4-216
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [negation_select, one_of, size]
    holding: null
    context: []
    text: "any blue block except the tiny one and the big one"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-217
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [only, relation]
    holding: null
    context: []
    text: "the only block on top of something"
    expect: {command: pick_up, object: z10}
  - id: d4-218
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [long, setup_sentence, reason, speed, superlative, perspective]
    holding: null
    context: []
    text: "My daughter built a little tower thing, a small box with a red block balanced on top. I'd like the block put on the white plate closest to me so she can't knock it over. Can you do that slowly?"
    expect: {object: z10, reference: z13, relation: 'on', speed: slow}
  - id: d4-219
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [move, distance, size, perspective, typo]
    holding: null
    context: []
    text: "the smalest box, move it 5cm to ur left"
    expect: {command: move, object: z06, direction: left, distance_m: 0.05}
  - id: d4-220
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [not_in_scene]
    holding: z02
    context: []
    text: "put it in the purple bowl"
    expect: {understood: false}
  - id: d4-221
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [pair, superlative, perspective]
    holding: null
    context: []
    text: "Of the two plates, the one closest to you."
    expect: {command: pick_up, object: z09}
  - id: d4-222
    scene: scenes/simple_books.yaml
    voice: polite
    tags: [placement, question]
    holding: yellow_block
    context: []
    text: "can you put it on the book for me?"
    expect: {command: place, object: yellow_block, reference: book, relation: 'on'}
  - id: d4-223
    scene: scenes/simple_books.yaml
    voice: careless
    tags: [pick_and_place, typo]
    holding: null
    context: []
    text: "pls put the orange blok on the laptop"
    expect: {object: orange_block, reference: laptop, relation: 'on'}
  - id: d4-224
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "pick up the block on my left"
    expect: {command: pick_up, object: yellow_block}
  - id: d4-225
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "pick up the green book"
    expect: {understood: false}
  - id: d4-226
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [conversation, correction, perspective]
    holding: null
    context: ["grab the block on your left"]
    text: "no, the other block"
    expect: {command: pick_up, object: yellow_block}
  - id: d4-227
    scene: scenes/simple_books.yaml
    voice: chatty
    tags: [placement, negation]
    holding: mug
    context: []
    text: "put it down, not on the laptop though. on the book"
    expect: {command: place, object: mug, reference: book, relation: 'on', negated: true, avoid: [laptop]}
  - id: d4-228
    scene: scenes/simple_books.yaml
    voice: chatty
    tags: [long, reason, setup_sentence, relation, perspective]
    holding: null
    context: []
    text: "I'm about to open my laptop and I don't want anything near it. The orange block is right beside it, on your side... well, your left. Could you grab it and put it next to the mug instead?"
    expect: {object: orange_block, reference: mug, relation: next_to}
  - id: d4-229
    scene: scenes/simple_books.yaml
    voice: terse
    tags: [release]
    holding: mug
    context: []
    text: "release it"
    expect: {command: release}
  - id: d4-230
    scene: scenes/simple_books.yaml
    voice: polite
    tags: [question]
    holding: null
    context: []
    text: "could you hand me the mug?"
    expect: {command: pick_up, object: mug}
  - id: d4-231
    scene: scenes/simple_books.yaml
    voice: careless
    tags: [pick_and_place, typo]
    holding: null
    context: []
    text: "put teh mug on hte book plz"
    expect: {object: mug, reference: book, relation: 'on'}
  - id: d4-232
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [move, distance, perspective]
    holding: null
    context: []
    text: "move the mug 10 cm to my left"
    expect: {command: move, object: mug, direction: right, distance_m: 0.1}
  - id: d4-233
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "pick up the block"
    expect: {ambiguous: true}
  - id: d4-234
    scene: scenes/simple_books.yaml
    voice: chatty
    tags: [conversation, placement, relation]
    holding: yellow_block
    context: ["pick up the yellow block"]
    text: "and now put it next to the book"
    expect: {command: place, object: yellow_block, reference: book, relation: next_to}
  - id: d4-235
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [negation_select]
    holding: null
    context: []
    text: "the block that isn't yellow"
    expect: {command: pick_up, object: orange_block}
  - id: d4-236
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "the blue block closest to me"
    expect: {command: pick_up, object: block_b}
  - id: d4-237
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "the blue block closest to you"
    expect: {command: pick_up, object: block_a}
  - id: d4-238
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["pick up the blue block closest to me"]
    text: "no, the other one"
    expect: {command: pick_up, object: block_a}
  - id: d4-239
    scene: scenes/simple_box.yaml
    voice: polite
    tags: [placement]
    holding: block_a
    context: []
    text: "Could you drop it in the bowl, please?"
    expect: {command: place, object: block_a, reference: bowl, relation: in}
  - id: d4-240
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [placement]
    holding: block_b
    context: []
    text: "put it on top of the box"
    expect: {command: place, object: block_b, reference: box, relation: 'on'}
  - id: d4-241
    scene: scenes/simple_box.yaml
    voice: precise
    tags: [negation_select, relation]
    holding: null
    context: []
    text: "Pick up the block that is not next to the bottle."
    expect: {command: pick_up, object: block_b}
  - id: d4-242
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "pick up the blue one"
    expect: {ambiguous: true}
  - id: d4-243
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "pick up the red bottle"
    expect: {understood: false}
  - id: d4-244
    scene: scenes/simple_box.yaml
    voice: polite
    tags: [long, setup_sentence, superlative, perspective]
    holding: null
    context: []
    text: "Okay, we're tidying. The bowl is on your left, way over there. I'd like the blue block that is closer to you to go in it. Could you do that, please? Thanks so much."
    expect: {object: block_a, reference: bowl, relation: in}
  - id: d4-245
    scene: scenes/simple_box.yaml
    voice: chatty
    tags: [move, distance]
    holding: null
    context: []
    text: "move the box a little toward me, about 10 cm"
    expect: {command: move, object: box, direction: forward, distance_m: 0.1}
  - id: d4-246
    scene: scenes/simple_box.yaml
    voice: careless
    tags: [pick_and_place, typo]
    holding: null
    context: []
    text: "put the botle in teh bowl"
    expect: {object: bottle, reference: bowl, relation: in}
  - id: d4-247
    scene: scenes/simple_box.yaml
    voice: chatty
    tags: [conversation, correction, placement]
    holding: block_b
    context: ["put it in the bowl"]
    text: "hmm no, on the box, not in the bowl"
    expect: {command: place, object: block_b, reference: box, relation: 'on'}
  - id: d4-248
    scene: scenes/simple_box.yaml
    voice: terse
    tags: [only]
    holding: null
    context: []
    text: "the only green thing"
    expect: {command: pick_up, object: bottle}
  - id: d4-249
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "the cup on my right"
    expect: {command: pick_up, object: red_cup}
  - id: d4-250
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [relation]
    holding: null
    context: []
    text: "grab the cup closest to the plate"
    expect: {command: pick_up, object: white_cup}
  - id: d4-251
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [conversation, placement]
    holding: red_cup
    context: ["pick up the red cup"]
    text: "and put it on the plate"
    expect: {command: place, object: red_cup, reference: plate, relation: 'on'}
  - id: d4-252
    scene: scenes/simple_cups.yaml
    voice: precise
    tags: [placement, relation, perspective]
    holding: white_cup
    context: []
    text: "Put it next to the can, on your left side of it."
    expect: {command: place, object: white_cup, reference: can, relation: left_of, perspective: robot}
  - id: d4-253
    scene: scenes/simple_cups.yaml
    voice: chatty
    tags: [conversation, correction]
    holding: null
    context: ["grab the white cup"]
    text: "wait, not that one, the other cup"
    expect: {command: pick_up, object: red_cup}
  - id: d4-254
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "pick up the green cup"
    expect: {understood: false}
  - id: d4-255
    scene: scenes/simple_cups.yaml
    voice: careless
    tags: [pick_and_place, typo]
    holding: null
    context: []
    text: "would u pick up the can n put it on the plate"
    expect: {object: can, reference: plate, relation: 'on'}
  - id: d4-256
    scene: scenes/simple_cups.yaml
    voice: polite
    tags: [question, move, distance, perspective]
    holding: null
    context: []
    text: "Could you possibly move the can 5 cm toward you?"
    expect: {command: move, object: can, direction: back, distance_m: 0.05}
  - id: d4-257
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "pick up the cup"
    expect: {ambiguous: true}
  - id: d4-258
    scene: scenes/simple_cups.yaml
    voice: terse
    tags: [conversation, stop]
    holding: null
    context: ["put the can on the plate"]
    text: "stop! stop right there"
    expect: {command: stop}
  - id: d4-259
    scene: scenes/simple_cups.yaml
    voice: chatty
    tags: [long, reason, orientation, pick_and_place]
    holding: null
    context: []
    text: "I'm going to pour something, so I'll need the red cup close to me. Please pick it up, carefully, and bring it over onto the plate, and keep it upright, it's already half full."
    expect: {object: red_cup, reference: plate, relation: 'on', orientation: upright}
  - id: d4-260
    scene: scenes/simple_cups.yaml
    voice: careless
    tags: [perspective, typo]
    holding: null
    context: []
    text: "the cup on ur right"
    expect: {command: pick_up, object: white_cup}
  - id: d4-261
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [negation_select]
    holding: null
    context: []
    text: "the cup that isn't red"
    expect: {command: pick_up, object: white_cup}
  - id: d4-262
    scene: scenes/simple_desk.yaml
    voice: polite
    tags: [placement, question]
    holding: red_block
    context: []
    text: "mind putting that on the book?"
    expect: {command: place, object: red_block, reference: book, relation: 'on'}
  - id: d4-263
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [pick_and_place, relation]
    holding: null
    context: []
    text: "put the red block next to the cup"
    expect: {object: red_block, reference: cup, relation: next_to}
  - id: d4-264
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [pick_and_place, negation]
    holding: null
    context: []
    text: "not on the laptop! put the cup on the book"
    expect: {object: cup, reference: book, relation: 'on', negated: true, avoid: [laptop]}
  - id: d4-265
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [conversation, placement, speed]
    holding: can
    context: ["pick up the can"]
    text: "now put it on the laptop, slowly"
    expect: {command: place, object: can, reference: laptop, relation: 'on', speed: slow}
  - id: d4-266
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "pick up the yellow laptop"
    expect: {understood: false}
  - id: d4-267
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "grab whatever is farthest from me"
    expect: {command: pick_up, object: can}
  - id: d4-268
    scene: scenes/simple_desk.yaml
    voice: careless
    tags: [relation, typo]
    holding: null
    context: []
    text: "pls pick up the cup thats next to teh book"
    expect: {command: pick_up, object: cup}
  - id: d4-269
    scene: scenes/simple_desk.yaml
    voice: polite
    tags: [question]
    holding: null
    context: []
    text: "can you give me the green can?"
    expect: {command: pick_up, object: can}
  - id: d4-270
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [long, setup_sentence, reason, pick_and_place, perspective]
    holding: null
    context: []
    text: "Sorry, my desk is a mess. The red block is over on my left and I keep knocking it with my elbow. Could you move it so it's on top of the blue book instead? The book's the flat blue thing nearest me."
    expect: {object: red_block, reference: book, relation: 'on'}
  - id: d4-271
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [conversation, negation]
    holding: cup
    context: ["put the cup on the laptop"]
    text: "no! do not put it on the laptop"
    expect: {object: cup, negated: true, avoid: [laptop]}
  - id: d4-272
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [move, distance, perspective]
    holding: null
    context: []
    text: "move the laptop 5 cm to your right"
    expect: {command: move, object: laptop, direction: right, distance_m: 0.05}
  - id: d4-273
    scene: scenes/simple_desk.yaml
    voice: precise
    tags: [negation_select, superlative, perspective]
    holding: null
    context: []
    text: "The thing that is not a block and not the cup, and is farthest from you."
    expect: {command: pick_up, object: book}
  - id: d4-274
    scene: scenes/simple_desk.yaml
    voice: polite
    tags: [pick_and_place]
    holding: null
    context: []
    text: "Would you mind putting the cup on the book?"
    expect: {object: cup, reference: book, relation: 'on'}
  - id: d4-275
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [conversation, placement, relation]
    holding: red_block
    context: ["pick up the block"]
    text: "and put it right beside the cup"
    expect: {command: place, object: red_block, reference: cup, relation: next_to}
  - id: d4-276
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [long, reason, negation, pick_and_place, superlative]
    holding: null
    context: []
    text: "I'm off to a meeting and I need my laptop clear and my cup near me. Could you move the white cup so it's on the blue book, the one nearest me? Don't put it anywhere near the laptop."
    expect: {object: cup, reference: book, relation: 'on', negated: true, avoid: [laptop]}
  - id: d4-277
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [placement]
    holding: green_block
    context: []
    text: "pop it in the bowl"
    expect: {command: place, object: green_block, reference: bowl, relation: in}
  - id: d4-278
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [pick_and_place]
    holding: null
    context: []
    text: "Please put the mug on the plate, if you can."
    expect: {object: mug, reference: plate, relation: 'on'}
  - id: d4-279
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [pick_and_place, speed]
    holding: null
    context: []
    text: "put the green block on the plate and go slowly near the person"
    expect: {object: green_block, reference: plate, relation: 'on', speed: slow}
  - id: d4-280
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [conversation, negation_select]
    holding: null
    context: ["pick up the green thing"]
    text: "the block, not the bottle"
    expect: {command: pick_up, object: green_block}
  - id: d4-281
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "pick up the green one"
    expect: {ambiguous: true}
  - id: d4-282
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "pick up the fork"
    expect: {understood: false}
  - id: d4-283
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [question, pick_and_place]
    holding: null
    context: []
    text: "would you mind putting the mug in the bowl?"
    expect: {object: mug, reference: bowl, relation: in}
  - id: d4-284
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [long, setup_sentence, relation, perspective, pick_and_place]
    holding: null
    context: []
    text: "I'm making breakfast and the counter's a bit crowded. The red mug is on my right, behind the bowl from where I'm standing. Could you pick the mug up and put it on the white plate, and try not to knock the bottle over?"
    expect: {object: mug, reference: plate, relation: 'on'}
  - id: d4-285
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [move, distance, perspective]
    holding: null
    context: []
    text: "move the bowl 10 cm away from me"
    expect: {command: move, object: bowl, direction: back, distance_m: 0.1}
  - id: d4-286
    scene: scenes/simple_kitchen.yaml
    voice: careless
    tags: [perspective, typo]
    holding: null
    context: []
    text: "grab the botle on ur right"
    expect: {command: pick_up, object: bottle}
  - id: d4-287
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [conversation, correction, placement]
    holding: green_block
    context: ["put it on the plate"]
    text: "actually, in the bowl"
    expect: {command: place, object: green_block, reference: bowl, relation: in}
  - id: d4-288
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "the thing closest to you"
    expect: {command: pick_up, object: green_block}
  - id: d4-289
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [pick_and_place, speed, reason]
    holding: null
    context: []
    text: "put the bottle on the plate, slowly, there's someone standing right there"
    expect: {object: bottle, reference: plate, relation: 'on', speed: slow}
  - id: d4-290
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [negation_select]
    holding: null
    context: []
    text: "the green thing that isn't the bottle"
    expect: {command: pick_up, object: green_block}
  - id: d4-291
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [conversation, self_correction, placement]
    holding: mug
    context: ["pick up the mug"]
    text: "put it on the plate. wait, no, into the bowl"
    expect: {command: place, object: mug, reference: bowl, relation: in}
  - id: d4-292
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "the block on my left"
    expect: {command: pick_up, object: green_block}
  - id: d4-293
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "the block on your left"
    expect: {command: pick_up, object: red_block}
  - id: d4-294
    scene: scenes/simple_two_blocks.yaml
    voice: careless
    tags: [placement, typo]
    holding: red_block
    context: []
    text: "put it on teh box"
    expect: {command: place, object: red_block, reference: box, relation: 'on'}
  - id: d4-295
    scene: scenes/simple_two_blocks.yaml
    voice: chatty
    tags: [conversation, correction]
    holding: null
    context: ["pick up the red block"]
    text: "sorry, I meant the green one"
    expect: {command: pick_up, object: green_block}
  - id: d4-296
    scene: scenes/simple_two_blocks.yaml
    voice: precise
    tags: [pick_and_place, relation, perspective]
    holding: null
    context: []
    text: "Put the green block to the right of the box, from my view."
    expect: {object: green_block, reference: box, relation: right_of, perspective: speaker}
  - id: d4-297
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [not_in_scene]
    holding: null
    context: []
    text: "pick up the blue block"
    expect: {understood: false}
  - id: d4-298
    scene: scenes/simple_two_blocks.yaml
    voice: terse
    tags: [ambiguous]
    holding: null
    context: []
    text: "get the block"
    expect: {ambiguous: true}
  - id: d4-299
    scene: scenes/simple_two_blocks.yaml
    voice: careless
    tags: [pick_and_place, typo]
    holding: null
    context: []
    text: "red 1 on teh box pls"
    expect: {object: red_block, reference: box, relation: 'on'}
  - id: d4-300
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [release]
    holding: green_block
    context: []
    text: "let go of it"
    expect: {command: release}
  - id: d4-301
    scene: scenes/simple_two_blocks.yaml
    voice: chatty
    tags: [long, setup_sentence, perspective, pick_and_place]
    holding: null
    context: []
    text: "Okay, quick test. There's a box in the middle and two blocks, one on each side of it. I want the block that's on your right, the robot's right, not mine, put on top of the box."
    expect: {object: green_block, reference: box, relation: 'on'}
  - id: d4-302
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [one_of]
    holding: null
    context: []
    text: "pick up either block, I do not care which"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-303
    scene: scenes/simple_two_blocks.yaml
    voice: precise
    tags: [pick_and_place, distance, relation, perspective]
    holding: null
    context: []
    text: "Pick up the red block and put it 10 cm to the left of the box, my left."
    expect: {object: red_block, reference: box, relation: left_of, perspective: speaker, distance_m: 0.1}
  - id: d4-304
    scene: scenes/simple_two_blocks.yaml
    voice: terse
    tags: [conversation, stop]
    holding: null
    context: ["put the red block on the box"]
    text: "stop"
    expect: {command: stop}
  - id: d4-305
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "pick up the second green block from my right"
    expect: {command: pick_up, object: green_2}
  - id: d4-306
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: terse
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "second green from your right"
    expect: {command: pick_up, object: green_3}
  - id: d4-307
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [conversation, correction, ordinal, perspective]
    holding: null
    context: ["pick up the second green block from your right"]
    text: "no, from MY right"
    expect: {command: pick_up, object: green_2}
  - id: d4-308
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "the orange block closest to me"
    expect: {command: pick_up, object: orange_1}
  - id: d4-309
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [relation]
    holding: null
    context: []
    text: "the green block right next to the orange block on your side"
    expect: {command: pick_up, object: green_3}
  - id: d4-310
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: careless
    tags: [ordinal, perspective, typo]
    holding: null
    context: []
    text: "2nd grn from my left"
    expect: {command: pick_up, object: green_3}
  - id: d4-311
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: chatty
    tags: [negation_select, one_of]
    holding: null
    context: []
    text: "a green block, one that is not on either end, whichever"
    expect: {ambiguous: false, command: pick_up}
  - id: d4-312
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: chatty
    tags: [long, setup_sentence, ordinal, perspective]
    holding: null
    context: []
    text: "Right, four green blocks, sort of scattered in a line from my left to my right. Counting from my right-hand side, skip the first one and take the next. That's the one I want."
    expect: {command: pick_up, object: green_2}
  - id: d4-313
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [impossible, ordinal]
    holding: null
    context: []
    text: "pick up the fifth green block from my right"
    expect: {understood: false}
  - id: d4-314
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [conversation, correction, perspective]
    holding: null
    context: ["pick up the green block on my far left"]
    text: "no, the next green one over, to my right"
    expect: {command: pick_up, object: green_3}
  - id: d4-315
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: plain
    tags: [placement]
    holding: cube
    context: []
    text: "put the cube on the table"
    expect: {command: place, object: cube, reference: table, relation: 'on'}
  - id: d4-316
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: plain
    tags: [conversation, negation]
    holding: cube
    context: ["put the cube on the table"]
    text: "don't put it there"
    expect: {object: cube, negated: true}
  - id: d4-317
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: plain
    tags: [placement, negation]
    holding: cube
    context: []
    text: "put it on the table but keep it away from the laptop"
    expect: {command: place, object: cube, reference: table, relation: 'on', avoid: [laptop]}
  - id: d4-318
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: polite
    tags: [placement, question]
    holding: cube
    context: []
    text: "could you just put it on the laptop?"
    expect: {command: place, object: cube, reference: laptop, relation: 'on'}
  - id: d4-319
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: precise
    tags: [placement, distance, relation, perspective]
    holding: cube
    context: []
    text: "Set it down 10 inches to my left of the laptop."
    expect: {command: place, object: cube, reference: laptop, relation: left_of, perspective: speaker, distance_m: 0.254}
  - id: d4-320
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: terse
    tags: [release]
    holding: cube
    context: []
    text: "let go"
    expect: {command: release}
  - id: d4-321
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: chatty
    tags: [long, reason, negation, placement]
    holding: cube
    context: []
    text: "Okay, I've got to type something in a second, so whatever you do, don't set that cube down on my laptop. Just put it on the table somewhere, anywhere's fine."
    expect: {command: place, object: cube, reference: table, relation: 'on', negated: true, avoid: [laptop]}
  - id: d4-322
    scene: ../../scenarios/put_cup_upright.yaml
    voice: plain
    tags: [placement, orientation]
    holding: cup
    context: []
    text: "put the cup on the plate and keep it upright"
    expect: {object: cup, reference: plate, relation: 'on', orientation: upright}
  - id: d4-323
    scene: ../../scenarios/put_cup_upright.yaml
    voice: terse
    tags: [keep, orientation]
    holding: cup
    context: []
    text: "keep it upright"
    expect: {command: keep, orientation: upright}
  - id: d4-324
    scene: ../../scenarios/put_cup_upright.yaml
    voice: chatty
    tags: [conversation, keep, orientation, reason]
    holding: cup
    context: ["put the cup on the plate"]
    text: "careful, keep it upright, it's full"
    expect: {command: keep, orientation: upright}
  - id: d4-325
    scene: ../../scenarios/put_cup_upright.yaml
    voice: polite
    tags: [placement, orientation, question]
    holding: cup
    context: []
    text: "can you put it on the plate upside down?"
    expect: {command: place, object: cup, reference: plate, relation: 'on', orientation: upside_down}
  - id: d4-326
    scene: ../../scenarios/put_cup_upright.yaml
    voice: plain
    tags: [placement, speed]
    holding: cup
    context: []
    text: "place it slowly on the green plate"
    expect: {command: place, object: cup, reference: plate, relation: 'on', speed: slow}
  - id: d4-327
    scene: ../../scenarios/put_cup_upright.yaml
    voice: polite
    tags: [question, placement, orientation]
    holding: cup
    context: []
    text: "could you lay it on its side on the plate, please?"
    expect: {command: place, object: cup, reference: plate, relation: 'on', orientation: sideways}
