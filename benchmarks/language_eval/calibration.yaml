# A fresh calibration set for the grounding's confidence (issue 10).
#
# What it is: hand-written commands to the table-top robot, each with what a careful robot should
# understand from it, in the item format of README.md in this directory (same fields, voices and
# tags as dev.yaml and test.yaml). It exists ONLY to fit the calibration of the grounding's
# `probability` and `alternatives` (and the thresholds for `understood` / `ambiguous`). It is never
# used for tuning: no corpus, lexicon, parser or model change may be made by looking at these items,
# and none of its sentences may be copied into the corpus or a lexicon. The calibration is fitted
# here precisely because the dev half has been tuned on and so overstates how often the grounding
# is right on new commands.
#
# Who wrote it and how: one helper session of this project ("calibset"), by hand, in one sitting.
# That session did not open or grep anything under dgg_drake/grounding/ (corpus generator, lexicon,
# parser, trained model), the grounding tests, benchmarks/bench_grounding.py, docs/evaluation.md,
# dev.yaml or test.yaml; it did not ground any item with the Grounder or `dgg-drake ground` and did
# not run the grounding benchmark. It read only this directory's README.md and check_items.py, the
# scene files (scenes/*.yaml, scenarios/*.yaml), dgg_drake/scenario.py, the paper and the README's
# "What you can say". The geometry behind every expectation (whose left, which is nearest to whom,
# what touches or sits between what) was worked out from the scene files with a scratch script kept
# outside the repository; every command and every expectation was written by hand.
#
# Frames and conventions are README.md's: the robot base is at the origin facing +x, the speaker
# stands across the table at (1.6, 0) facing it (the speaker's left is the robot's right, -y);
# "top"/"at the back" is the robot's side of the table, "bottom" the speaker's; `direction` is in
# the robot's frame; `perspective` is given only where the text says whose frame it is. About a
# tenth of the items are ones the robot should not act on (a colour or object that is not in the
# scene, nonsense, an ordinal past the end, genuinely ambiguous requests).
#
# Validated with benchmarks/language_eval/check_items.py (tests/test_language_eval_set.py runs it on
# this file too). Ids start with "cal-" so they never collide with the evaluation halves'.
items:
  - id: cal-ba-01
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "red block closest to me"
    expect: {understood: true, command: pick_up, object: b12}
  - id: cal-ba-02
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [typo, relation, touching]
    holding: null
    context: []
    text: "grab the grene block thats touching the yellow one"
    expect: {understood: true, command: pick_up, object: b06}
  - id: cal-ba-03
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the third red block counting from your left."
    expect: {understood: true, command: pick_up, object: b08}
  - id: cal-ba-04
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [politeness, superlative, robot]
    holding: null
    context: []
    text: "Would you be so kind as to pass me the blue block that's nearest to you?"
    expect: {understood: true, command: pick_up, object: b03}
  - id: cal-ba-05
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [setup, group, region, filler]
    holding: null
    context: []
    text: "okay so there's a row of blocks right in front of me, and I want the yellow one in that row"
    expect: {understood: true, command: pick_up, object: b14}
  - id: cal-ba-06
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "pick up the leftmost green block from my point of view"
    expect: {understood: true, command: pick_up, object: b09}
  - id: cal-ba-07
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "take the yellow block furthest to my right"
    expect: {understood: true, command: pick_up, object: b07}
  - id: cal-ba-08
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [typo, perspective, question]
    holding: null
    context: []
    text: "can u hand me teh blue one on ur left"
    expect: {understood: true, command: pick_up, object: b11}
  - id: cal-ba-09
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [between, group, region]
    holding: null
    context: []
    text: "In the middle row, pick up the block that sits between the red block and the blue block."
    expect: {understood: true, command: pick_up, object: b09}
  - id: cal-ba-10
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "pick up the red block"
    expect: {ambiguous: true}
  - id: cal-ba-11
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [absent_colour]
    holding: null
    context: []
    text: "pink block"
    expect: {understood: false}
  - id: cal-ba-12
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [filler, superlative, speaker]
    holding: null
    context: []
    text: "Hmm, let me see... the yellow block that is closest to me, that one, pick it up please"
    expect: {understood: true, command: pick_up, object: b14}
  - id: cal-ba-13
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [superlative, robot]
    holding: null
    context: []
    text: "yellow block nearest you"
    expect: {understood: true, command: pick_up, object: b04}
  - id: cal-ba-14
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [conversation, correction, touching]
    holding: null
    context: ["pick up the green block closest to me"]
    text: "no, the other one, the one touching the yellow block"
    expect: {understood: true, command: pick_up, object: b06}
  - id: cal-ba-15
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [region, superlative, perspective]
    holding: null
    context: []
    text: "Pick up the block at the far right end of the row closest to me, as I see it."
    expect: {understood: true, command: pick_up, object: b11}
  - id: cal-ba-16
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [ordinal, number_words, perspective]
    holding: null
    context: []
    text: "pick up 2nd blue from my left"
    expect: {understood: true, command: pick_up, object: b15}
  - id: cal-ba-17
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [politeness, superlative, speaker]
    holding: null
    context: []
    text: "Could you please grab the green block that's farthest from me?"
    expect: {understood: true, command: pick_up, object: b02}
  - id: cal-ba-18
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [region, superlative]
    holding: null
    context: []
    text: "pick up the green block nearest the edge of the table on my side"
    expect: {understood: true, command: pick_up, object: b13}
  - id: cal-ba-19
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [nonsense]
    holding: null
    context: []
    text: "flibber the wobble to the grunk"
    expect: {understood: false}
  - id: cal-ba-20
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [ordinal_past_end, unattributed_perspective]
    holding: null
    context: []
    text: "pick up the fifth yellow block from the left"
    expect: {understood: false}
  - id: cal-ba-21
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [middle, region, group]
    holding: null
    context: []
    text: "From the row of five blocks nearest to you, take the one in the middle."
    expect: {understood: true, command: pick_up, object: b03}
  - id: cal-ba-22
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [setup, superlative, nested, long]
    holding: null
    context: []
    text: "There are four red blocks scattered around. I'm after the one that's nearest to the blue block in the middle of your row, the row right by you."
    expect: {understood: true, command: pick_up, object: b08}
  - id: cal-ba-23
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [placement, perspective, conversation]
    holding: b12
    context: ["pick up the red block closest to me"]
    text: "now set it down to the right of the yellow block in my row, my right"
    expect: {understood: true, command: place, object: b12, reference: b14, relation: right_of, perspective: speaker}
  - id: cal-ba-24
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [placement, distance]
    holding: b03
    context: []
    text: "Put it about 15 centimetres in front of the green block nearest to me."
    expect: {understood: true, command: place, object: b03, reference: b13, relation: in_front_of, distance_m: 0.15}
  - id: cal-ba-25
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [stop, filler]
    holding: b03
    context: []
    text: "whoa whoa, stop right there"
    expect: {understood: true, command: stop}
  - id: cal-ba-26
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [long, setup, region, perspective, superlative]
    holding: null
    context: []
    text: "Okay so I'm looking at this whole mess of blocks from my side of the table. In the row nearest to me, all the way on my left, there's a blue block sitting at the end. That's the one I'd like you to pick up, thanks."
    expect: {understood: true, command: pick_up, object: b15}
  - id: cal-ba-27
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [relative_clause, region, robot]
    holding: null
    context: []
    text: "I need you to pick up the yellow block which is in the row closest to you."
    expect: {understood: true, command: pick_up, object: b04}
  - id: cal-ba-28
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [contraction, region, number_words]
    holding: null
    context: []
    text: "lets grab the red 1 in the middle row"
    expect: {understood: true, command: pick_up, object: b08}
  - id: cal-ba-29
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [reduced_relative, relation, perspective, region]
    holding: null
    context: []
    text: "Pick up the green block sitting just to the left of the yellow one in the middle row, your left."
    expect: {understood: true, command: pick_up, object: b06}
  - id: cal-ba-30
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [map_words, unattributed_perspective]
    holding: null
    context: []
    text: "top right red"
    expect: {understood: true, command: pick_up, object: b01}
  - id: cal-ba-31
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [long, setup, ordinal, perspective, region, number_words]
    holding: null
    context: []
    text: "Alright, I'll try to explain this properly because there are a lot of blocks. Forget the row right in front of me and forget the row on your side. Look at the middle row, the five blocks across the middle of the table. Starting from my right-hand end, count along: one, two, three. The third block along is the one I want you to pick up for me."
    expect: {understood: true, command: pick_up, object: b08}
  - id: cal-gr-01
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [group, lone]
    holding: null
    context: []
    text: "the lone green block"
    expect: {understood: true, command: pick_up, object: g05}
  - id: cal-gr-02
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [relation, surrounded]
    holding: null
    context: []
    text: "pick up the blue block surrounded by red blocks"
    expect: {understood: true, command: pick_up, object: g09}
  - id: cal-gr-03
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [group, cluster, perspective, superlative, filler]
    holding: null
    context: []
    text: "so there's a little square of four green blocks over on your left. from that group, I want the one nearest me and on my right-hand side"
    expect: {understood: true, command: pick_up, object: g04}
  - id: cal-gr-04
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [politeness, relation, on_top]
    holding: null
    context: []
    text: "Would you mind picking up the orange block that's sitting on the book?"
    expect: {understood: true, command: pick_up, object: g16}
  - id: cal-gr-05
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [group, lone, pair]
    holding: null
    context: []
    text: "Take the yellow block that stands by itself, away from the pair."
    expect: {understood: true, command: pick_up, object: g08}
  - id: cal-gr-06
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [typo, group, pair, perspective]
    holding: null
    context: []
    text: "pik up the yelow one on the rite of the pair, my rite"
    expect: {understood: true, command: pick_up, object: g07}
  - id: cal-gr-07
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "pick up the red block closest to me"
    expect: {understood: true, command: pick_up, object: g18}
  - id: cal-gr-08
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [conversation, correction, relation, perspective]
    holding: null
    context: ["grab the red block closest to me"]
    text: "no, sorry, I meant the red one right in front of the blue block, on my side of it"
    expect: {understood: true, command: pick_up, object: g13}
  - id: cal-gr-09
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [ambiguous, cluster]
    holding: null
    context: []
    text: "pick up the green block in the cluster"
    expect: {ambiguous: true}
  - id: cal-gr-10
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [absent_object, politeness]
    holding: null
    context: []
    text: "could you hand me the bottle, please?"
    expect: {understood: false}
  - id: cal-gr-11
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [placement, conversation, container]
    holding: g16
    context: ["take the orange block off the book"]
    text: "and drop it in the orange cup"
    expect: {understood: true, command: place, object: g16, reference: g17, relation: in}
  - id: cal-gr-12
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [negative_selection, surrounded]
    holding: null
    context: []
    text: "pick up the blue block that isn't surrounded by reds"
    expect: {understood: true, command: pick_up, object: g14}
  - id: cal-gr-13
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [contraction, typo, relation, perspective]
    holding: null
    context: []
    text: "gimme the red 1 on the left side of the blue one, your left"
    expect: {understood: true, command: pick_up, object: g10}
  - id: cal-gr-14
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [relation, behind, perspective]
    holding: null
    context: []
    text: "Pick up the red block directly behind the blue one, as seen from where I stand."
    expect: {understood: true, command: pick_up, object: g12}
  - id: cal-gr-15
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [filler, setup]
    holding: null
    context: []
    text: "Um, yeah, the cup. The orange cup. Could you pick that up?"
    expect: {understood: true, command: pick_up, object: g17}
  - id: cal-gr-16
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [politeness, superlative, robot]
    holding: null
    context: []
    text: "If it's not too much trouble, could you grab the blue block nearest to you?"
    expect: {understood: true, command: pick_up, object: g14}
  - id: cal-gr-17
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "pick up the second yellow block from your right"
    expect: {understood: true, command: pick_up, object: g06}
  - id: cal-gr-18
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [nonsense]
    holding: null
    context: []
    text: "block block put the the under of"
    expect: {understood: false}
  - id: cal-gr-19
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [placement, conversation, lone]
    holding: g08
    context: ["pick up the lone yellow block"]
    text: "set it down beside the green block that's on its own"
    expect: {understood: true, command: place, object: g08, reference: g05, relation: next_to}
  - id: cal-gr-20
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [group, only]
    holding: null
    context: []
    text: "only orange block"
    expect: {understood: true, command: pick_up, object: g16}
  - id: cal-gr-21
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [lone, perspective]
    holding: null
    context: []
    text: "pick up the green block that's off on its own on my left"
    expect: {understood: true, command: pick_up, object: g05}
  - id: cal-gr-22
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [keep, orientation, conversation]
    holding: g17
    context: ["pick up the orange cup"]
    text: "careful, there's water in it, keep it upright"
    expect: {understood: true, command: keep, orientation: upright}
  - id: cal-gr-23
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [want, superlative, robot]
    holding: null
    context: []
    text: "I want the red block that's furthest from you, please."
    expect: {understood: true, command: pick_up, object: g18}
  - id: cal-gr-24
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [typo, reduced_relative, on_top]
    holding: null
    context: []
    text: "pick up teh block sittin on the book"
    expect: {understood: true, command: pick_up, object: g16}
  - id: cal-gr-25
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [conversation, correction, relation, perspective]
    holding: null
    context: ["pick up the blue block surrounded by reds"]
    text: "actually, no, the red one just to my left of it"
    expect: {understood: true, command: pick_up, object: g11}
  - id: cal-gr-26
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [cluster, superlative, perspective]
    holding: null
    context: []
    text: "Pick up the green block in the cluster that is farthest from me and farthest to my left."
    expect: {understood: true, command: pick_up, object: g01}
  - id: cal-gr-27
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [long, negative_selection, lone, relation, pick_and_place, politeness]
    holding: null
    context: []
    text: "Sorry to bother you again. I know there are a lot of red blocks around that blue one in the middle, but I don't want any of those. There's one more red block off by itself, closer to me than the others, near the two yellow blocks. Could you pick that one up and put it on the book, please?"
    expect: {understood: true, object: g18, reference: g15, relation: 'on'}
  - id: cal-la-01
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [relation, on_top]
    holding: null
    context: []
    text: "pick up the blue block on the plate"
    expect: {understood: true, command: pick_up, object: k07}
  - id: cal-la-02
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [relative_clause, relation]
    holding: null
    context: []
    text: "Pick up the red block that is right next to the cup."
    expect: {understood: true, command: pick_up, object: k03}
  - id: cal-la-03
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [negative_selection, superlative, contraction]
    holding: null
    context: []
    text: "grab the red block thats not near the cup and closest to me"
    expect: {understood: true, command: pick_up, object: k04}
  - id: cal-la-04
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [setup, relation, next_to, perspective, filler]
    holding: null
    context: []
    text: "okay, so see the bowl? there's a blue block just beside it, over on my left. that one please"
    expect: {understood: true, command: pick_up, object: k08}
  - id: cal-la-05
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [politeness, superlative, landmark]
    holding: null
    context: []
    text: "Could you pick up the green block closest to the bowl, please?"
    expect: {understood: true, command: pick_up, object: k12}
  - id: cal-la-06
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [placement, conversation]
    holding: k03
    context: ["pick up the red block next to the cup"]
    text: "put it on the plate"
    expect: {understood: true, command: place, object: k03, reference: plate, relation: 'on'}
  - id: cal-la-07
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [placement, container]
    holding: k06
    context: []
    text: "into the bowl"
    expect: {understood: true, command: place, object: k06, reference: bowl, relation: in}
  - id: cal-la-08
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "pick up the green block"
    expect: {ambiguous: true}
  - id: cal-la-09
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [absent_colour]
    holding: null
    context: []
    text: "pick up the yellow block"
    expect: {understood: false}
  - id: cal-la-10
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the second green block from my right."
    expect: {understood: true, command: pick_up, object: k11}
  - id: cal-la-11
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [relation, landmark]
    holding: null
    context: []
    text: "blue block by the cup"
    expect: {understood: true, command: pick_up, object: k06}
  - id: cal-la-12
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [map_words, unattributed_perspective]
    holding: null
    context: []
    text: "take the red block at the top left of the table"
    expect: {understood: true, command: pick_up, object: k03}
  - id: cal-la-13
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [setup, negative_selection, superlative, long]
    holding: null
    context: []
    text: "There are four blue blocks. One of them is on the plate and I don't want that one. Of the other three, give me the one nearest to me."
    expect: {understood: true, command: pick_up, object: k08}
  - id: cal-la-14
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "Pick up the green block that is farthest to your left."
    expect: {understood: true, command: pick_up, object: k10}
  - id: cal-la-15
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [typo, relation, perspective, number_words]
    holding: null
    context: []
    text: "grab the red 1 just to the left of the plate, my left"
    expect: {understood: true, command: pick_up, object: k02}
  - id: cal-la-16
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [move, distance, perspective]
    holding: k07
    context: []
    text: "move it 10 cm to the left, your left"
    expect: {understood: true, command: move, direction: left, distance_m: 0.1}
  - id: cal-la-17
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [move, distance, number_words, filler]
    holding: k07
    context: []
    text: "lift it up a bit, like five centimetres"
    expect: {understood: true, command: move, direction: up, distance_m: 0.05}
  - id: cal-la-18
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [politeness, region, perspective]
    holding: null
    context: []
    text: "When you get a chance, please pick up the green block way over on the edge on my right."
    expect: {understood: true, command: pick_up, object: k10}
  - id: cal-la-19
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [negation, conversation, container]
    holding: k03
    context: ["pick up the red block next to the cup", "put it in the bowl"]
    text: "no wait, don't put it in the bowl"
    expect: {understood: true, negated: true, avoid: [bowl]}
  - id: cal-la-20
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [stop]
    holding: k07
    context: []
    text: "STOP"
    expect: {understood: true, command: stop}
  - id: cal-la-21
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [release, conversation]
    holding: k04
    context: ["pick up the red block closest to me"]
    text: "ok let go of it"
    expect: {understood: true, command: release}
  - id: cal-la-22
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [superlative, speaker, filler]
    holding: null
    context: []
    text: "the green block right by the edge closest to me, you know the one, yeah, that one"
    expect: {understood: true, command: pick_up, object: k11}
  - id: cal-la-23
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [question, perspective, region]
    holding: null
    context: []
    text: "Can you pick up the red block way over on your left for me?"
    expect: {understood: true, command: pick_up, object: k01}
  - id: cal-la-24
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [nested, relation, landmark]
    holding: null
    context: []
    text: "grab the green one near the blue block by the bowl"
    expect: {understood: true, command: pick_up, object: k12}
  - id: cal-la-25
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "cup"
    expect: {understood: true, command: pick_up, object: cup}
  - id: cal-mx-01
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [colour, category]
    holding: null
    context: []
    text: "pick up the red cup"
    expect: {understood: true, command: pick_up, object: m01}
  - id: cal-mx-02
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [colour, category]
    holding: null
    context: []
    text: "white can"
    expect: {understood: true, command: pick_up, object: m06}
  - id: cal-mx-03
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "grab the red block"
    expect: {ambiguous: true}
  - id: cal-mx-04
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "Pick up the red block that is closest to me."
    expect: {understood: true, command: pick_up, object: m11}
  - id: cal-mx-05
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [typo, relation, landmark]
    holding: null
    context: []
    text: "pick up the blu block by the red bowl"
    expect: {understood: true, command: pick_up, object: m10}
  - id: cal-mx-06
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [politeness, question, relation]
    holding: null
    context: []
    text: "Could you hand me the white block that's nearest the white can?"
    expect: {understood: true, command: pick_up, object: m14}
  - id: cal-mx-07
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [placement, container, conversation]
    holding: m10
    context: ["pick up the blue block next to the red bowl"]
    text: "now put it in the bowl"
    expect: {understood: true, command: place, object: m10, reference: m07, relation: in}
  - id: cal-mx-08
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [placement]
    holding: m06
    context: []
    text: "on the plate"
    expect: {understood: true, command: place, object: m06, reference: m12, relation: 'on'}
  - id: cal-mx-09
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [absent_object]
    holding: null
    context: []
    text: "pick up the laptop"
    expect: {understood: false}
  - id: cal-mx-10
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [absent_colour, contraction]
    holding: null
    context: []
    text: "gimme the green cup"
    expect: {understood: false}
  - id: cal-mx-11
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [setup, middle, group]
    holding: null
    context: []
    text: "Okay, there are three cups lined up on your side of the table. The one in the middle, that's the one I want."
    expect: {understood: true, command: pick_up, object: m02}
  - id: cal-mx-12
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the third cup from my right."
    expect: {understood: true, command: pick_up, object: m03}
  - id: cal-mx-13
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "pick up the can that's farthest to your left"
    expect: {understood: true, command: pick_up, object: m04}
  - id: cal-mx-14
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [between]
    holding: null
    context: []
    text: "pick up the can between the red one and the white one"
    expect: {understood: true, command: pick_up, object: m05}
  - id: cal-mx-15
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [negative_selection, relation]
    holding: null
    context: []
    text: "pick up the blue block that isn't near the bowl"
    expect: {understood: true, command: pick_up, object: m13}
  - id: cal-mx-16
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [relative_clause, relation]
    holding: null
    context: []
    text: "Grab the white block which is next to the red can."
    expect: {understood: true, command: pick_up, object: m09}
  - id: cal-mx-17
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [map_words, unattributed_perspective]
    holding: null
    context: []
    text: "red block bottom right"
    expect: {understood: true, command: pick_up, object: m11}
  - id: cal-mx-18
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [conversation, correction]
    holding: null
    context: ["pick up the blue cup"]
    text: "sorry, not that, I meant the blue can"
    expect: {understood: true, command: pick_up, object: m05}
  - id: cal-mx-19
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [politeness, long, placement, perspective]
    holding: null
    context: []
    text: "Hi robot, if you don't mind, I'd like you to take the white cup and set it down on the plate over on my right, thanks."
    expect: {understood: true, object: m02, reference: m12, relation: 'on'}
  - id: cal-mx-20
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [filler]
    holding: null
    context: []
    text: "pick up the bowl lol"
    expect: {understood: true, command: pick_up, object: m07}
  - id: cal-mx-21
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [move, distance, direction]
    holding: m01
    context: []
    text: "move it back 10 cm, towards you"
    expect: {understood: true, command: move, direction: back, distance_m: 0.1}
  - id: cal-mx-22
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [placement, speed, conversation]
    holding: m02
    context: ["pick up the white cup"]
    text: "put it on the plate, but go slowly, it's full"
    expect: {understood: true, command: place, object: m02, reference: m12, relation: 'on', speed: slow}
  - id: cal-mx-23
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [politeness]
    holding: null
    context: []
    text: "Would you mind fetching the blue can for me?"
    expect: {understood: true, command: pick_up, object: m05}
  - id: cal-mx-24
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [long, setup, group, perspective, superlative]
    holding: null
    context: []
    text: "Right, so on your side there are three cups, and in front of them, closer to me, there are three cans. I'm interested in the cans, not the cups. The one on my far left, please."
    expect: {understood: true, command: pick_up, object: m06}
  - id: cal-mx-25
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [pick_and_place, superlative, robot, contraction, container]
    holding: null
    context: []
    text: "put the red block near u in the red bowl"
    expect: {understood: true, object: m08, reference: m07, relation: in}
  - id: cal-mx-26
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [relative_clause, superlative, robot]
    holding: null
    context: []
    text: "Pick up the white block that is farthest from you."
    expect: {understood: true, command: pick_up, object: m14}
  - id: cal-ro-01
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, perspective, group, region]
    holding: null
    context: []
    text: "In the row nearest to me, pick up the third block from my left."
    expect: {understood: true, command: pick_up, object: r05}
  - id: cal-ro-02
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [ordinal, perspective, group, region]
    holding: null
    context: []
    text: "In the row nearest to you, take the second block from your left."
    expect: {understood: true, command: pick_up, object: r09}
  - id: cal-ro-03
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [ordinal, number_words, perspective, region]
    holding: null
    context: []
    text: "grab 3rd red from my right in the back row"
    expect: {understood: true, command: pick_up, object: r11}
  - id: cal-ro-04
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "pick up the yellow block on my left"
    expect: {understood: true, command: pick_up, object: r15}
  - id: cal-ro-05
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [politeness, perspective]
    holding: null
    context: []
    text: "Could you please pick up the yellow block on your left?"
    expect: {understood: true, command: pick_up, object: r14}
  - id: cal-ro-06
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [setup, group, perspective]
    holding: null
    context: []
    text: "so, two rows, right? In the one closer to me there are two red blocks. Grab the one on my right."
    expect: {understood: true, command: pick_up, object: r02}
  - id: cal-ro-07
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [ordinal_past_end, perspective]
    holding: null
    context: []
    text: "pick up the seventh red block from your left"
    expect: {understood: false}
  - id: cal-ro-08
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [middle, region]
    holding: null
    context: []
    text: "pick up the block in the middle of the row closest to me"
    expect: {understood: true, command: pick_up, object: r04}
  - id: cal-ro-09
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [ambiguous, between, region]
    holding: null
    context: []
    text: "pick up the green block between the two red ones in the back row"
    expect: {ambiguous: true}
  - id: cal-ro-10
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [superlative, perspective, region]
    holding: null
    context: []
    text: "Take the green block at the end of the row in front of me, on your right."
    expect: {understood: true, command: pick_up, object: r07}
  - id: cal-ro-11
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [superlative, region]
    holding: null
    context: []
    text: "take the green block in the back row that's closest to the middle of the table"
    expect: {understood: true, command: pick_up, object: r10}
  - id: cal-ro-12
    scene: scenes/clutter_rows.yaml
    voice: terse
    tags: [superlative, perspective, region]
    holding: null
    context: []
    text: "leftmost block, back row, your left"
    expect: {understood: true, command: pick_up, object: r08}
  - id: cal-ro-13
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [placement, conversation]
    holding: r14
    context: ["pick up the yellow block on your left"]
    text: "set it next to the other yellow block"
    expect: {understood: true, command: place, object: r14, reference: r15, relation: next_to}
  - id: cal-ro-14
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [placement, middle, on_top]
    holding: r15
    context: []
    text: "put it on top of the green block in the middle of the row nearest me"
    expect: {understood: true, command: place, object: r15, reference: r04, relation: 'on'}
  - id: cal-ro-15
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [ordinal, number_words, perspective, typo]
    holding: null
    context: []
    text: "pickup the 2nd green from ur right in the row by me"
    expect: {understood: true, command: pick_up, object: r06}
  - id: cal-ro-16
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [setup, ordinal, perspective, long]
    holding: null
    context: []
    text: "Alright, this one's a bit tricky. Look at the row on your side. Count the red blocks starting from my left. I want the second one."
    expect: {understood: true, command: pick_up, object: r11}
  - id: cal-ro-17
    scene: scenes/clutter_rows.yaml
    voice: precise
    tags: [superlative, perspective, region]
    holding: null
    context: []
    text: "In the back row, pick up the green block furthest to my left."
    expect: {understood: true, command: pick_up, object: r12}
  - id: cal-ro-18
    scene: scenes/clutter_rows.yaml
    voice: terse
    tags: [stop]
    holding: r04
    context: []
    text: "hold on, stop"
    expect: {understood: true, command: stop}
  - id: cal-ro-19
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [politeness, superlative, perspective, region]
    holding: null
    context: []
    text: "Please pick up the red block furthest to your right in the row nearest me."
    expect: {understood: true, command: pick_up, object: r05}
  - id: cal-ro-20
    scene: scenes/clutter_rows.yaml
    voice: plain
    tags: [relation, between, region]
    holding: null
    context: []
    text: "pick up the yellow block between the two rows on my right"
    expect: {understood: true, command: pick_up, object: r14}
  - id: cal-ro-21
    scene: scenes/clutter_rows.yaml
    voice: chatty
    tags: [setup, between, region, perspective, long]
    holding: null
    context: []
    text: "Okay, in the row on your side there's a green block stuck between two reds. Well, there are two like that. I want the one more to my right."
    expect: {understood: true, command: pick_up, object: r10}
  - id: cal-ro-22
    scene: scenes/clutter_rows.yaml
    voice: polite
    tags: [politeness, region, superlative, perspective]
    holding: null
    context: []
    text: "I need you to pick up the green block at the very end of the row closest to me, on my right."
    expect: {understood: true, command: pick_up, object: r01}
  - id: cal-ro-23
    scene: scenes/clutter_rows.yaml
    voice: careless
    tags: [ordinal, number_words, perspective, region, contraction]
    holding: null
    context: []
    text: "hand me the block thats 2nd from ur right in the row by u"
    expect: {understood: true, command: pick_up, object: r12}
  - id: cal-sz-01
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [size, superlative]
    holding: null
    context: []
    text: "pick up the smallest blue block"
    expect: {understood: true, command: pick_up, object: z01}
  - id: cal-sz-02
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [size, superlative]
    holding: null
    context: []
    text: "biggest blue block"
    expect: {understood: true, command: pick_up, object: z03}
  - id: cal-sz-03
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [size, filler]
    holding: null
    context: []
    text: "oh, and grab the little red one too, would you"
    expect: {understood: true, command: pick_up, object: z04}
  - id: cal-sz-04
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [size]
    holding: null
    context: []
    text: "pick up the tall box"
    expect: {understood: true, command: pick_up, object: z08}
  - id: cal-sz-05
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [relation, on_top, relative_clause]
    holding: null
    context: []
    text: "Pick up the red block that is sitting on top of the box."
    expect: {understood: true, command: pick_up, object: z10}
  - id: cal-sz-06
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [placement, size, container]
    holding: z01
    context: []
    text: "put it in the big box"
    expect: {understood: true, command: place, object: z01, reference: z07, relation: in}
  - id: cal-sz-07
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [placement, superlative, speaker, politeness]
    holding: z04
    context: []
    text: "Could you put it on the plate closest to me, please?"
    expect: {understood: true, command: place, object: z04, reference: z13, relation: 'on'}
  - id: cal-sz-08
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [size, negative_selection, superlative, robot, long]
    holding: null
    context: []
    text: "Of the blue blocks, skip the biggest and the smallest, and give me the one nearest to you."
    expect: {understood: true, command: pick_up, object: z02}
  - id: cal-sz-09
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [typo, size, superlative]
    holding: null
    context: []
    text: "grab teh smalest box"
    expect: {understood: true, command: pick_up, object: z06}
  - id: cal-sz-10
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [absent_colour]
    holding: null
    context: []
    text: "pick up the green block"
    expect: {understood: false}
  - id: cal-sz-11
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [size]
    holding: null
    context: []
    text: "Pick up the medium-sized red block."
    expect: {understood: true, command: pick_up, object: z10}
  - id: cal-sz-12
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [setup, size, placement, perspective]
    holding: null
    context: []
    text: "Uh, so there's a blue book over on my left, yeah? Put the tiny blue block on it."
    expect: {understood: true, object: z01, reference: z12, relation: 'on'}
  - id: cal-sz-13
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [size, superlative, landmark]
    holding: null
    context: []
    text: "take the ordinary-sized blue block that's closest to the big blue one"
    expect: {understood: true, command: pick_up, object: z11}
  - id: cal-sz-14
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [politeness, superlative, landmark]
    holding: null
    context: []
    text: "Would you mind handing me the red block that's closest to the book?"
    expect: {understood: true, command: pick_up, object: z05}
  - id: cal-sz-15
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "pick up the second blue block from my right"
    expect: {understood: true, command: pick_up, object: z02}
  - id: cal-sz-16
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [placement, distance, perspective, size]
    holding: z11
    context: []
    text: "Put it 20 centimetres to the right of the big box, my right."
    expect: {understood: true, command: place, object: z11, reference: z07, relation: right_of, perspective: speaker, distance_m: 0.2}
  - id: cal-sz-17
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [superlative, robot]
    holding: null
    context: []
    text: "plate nearest you"
    expect: {understood: true, command: pick_up, object: z09}
  - id: cal-sz-18
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [one_of, negative_selection, size]
    holding: null
    context: []
    text: "any blue block is fine, except the tiny one"
    expect: {understood: true, ambiguous: false, command: pick_up}
  - id: cal-sz-19
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [nonsense]
    holding: null
    context: []
    text: "zorp the florp quikly"
    expect: {understood: false}
  - id: cal-sz-20
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [size, superlative, region]
    holding: null
    context: []
    text: "pick up the biggest red block"
    expect: {understood: true, command: pick_up, object: z05}
  - id: cal-sz-21
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [relation, on_top, politeness]
    holding: null
    context: []
    text: "Please pick up the box with the red block on it."
    expect: {understood: true, command: pick_up, object: z06}
  - id: cal-sz-22
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [size, superlative, correction, filler]
    holding: null
    context: []
    text: "I want the shortest box, umm, no, the tallest one actually"
    expect: {understood: true, command: pick_up, object: z08}
  - id: cal-sz-23
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [typo, size]
    holding: null
    context: []
    text: "pick up teh big red block"
    expect: {understood: true, command: pick_up, object: z05}
  - id: cal-bk-01
    scene: scenes/simple_books.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "mug"
    expect: {understood: true, command: pick_up, object: mug}
  - id: cal-bk-02
    scene: scenes/simple_books.yaml
    voice: polite
    tags: [question, politeness]
    holding: null
    context: []
    text: "can you get me the yellow block?"
    expect: {understood: true, command: pick_up, object: yellow_block}
  - id: cal-bk-03
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [placement]
    holding: orange_block
    context: []
    text: "put it on the laptop"
    expect: {understood: true, command: place, object: orange_block, reference: laptop, relation: 'on'}
  - id: cal-bk-04
    scene: scenes/simple_books.yaml
    voice: careless
    tags: [negation, contraction]
    holding: yellow_block
    context: []
    text: "dont put it on the book"
    expect: {understood: true, negated: true, avoid: [book]}
  - id: cal-bk-05
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [pick_and_place]
    holding: null
    context: []
    text: "put the mug on the book"
    expect: {understood: true, object: mug, reference: book, relation: 'on'}
  - id: cal-bk-06
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [relation, landmark]
    holding: null
    context: []
    text: "pick up the block by the laptop"
    expect: {understood: true, command: pick_up, object: orange_block}
  - id: cal-bk-07
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [absent_colour]
    holding: null
    context: []
    text: "grab the green block"
    expect: {understood: false}
  - id: cal-bk-08
    scene: scenes/simple_books.yaml
    voice: terse
    tags: [perspective]
    holding: null
    context: []
    text: "block on my right"
    expect: {understood: true, command: pick_up, object: orange_block}
  - id: cal-bk-09
    scene: scenes/simple_books.yaml
    voice: chatty
    tags: [filler, contraction, question]
    holding: null
    context: []
    text: "ok um so the laptop, leave it, I need the orange block, can u grab that"
    expect: {understood: true, command: pick_up, object: orange_block}
  - id: cal-bk-10
    scene: scenes/simple_books.yaml
    voice: precise
    tags: [move, distance, number_words]
    holding: mug
    context: []
    text: "Move it up ten centimetres."
    expect: {understood: true, command: move, direction: up, distance_m: 0.1}
  - id: cal-bk-11
    scene: scenes/simple_books.yaml
    voice: polite
    tags: [placement, speed, politeness]
    holding: mug
    context: []
    text: "please set it down next to the laptop, and do it slowly"
    expect: {understood: true, command: place, object: mug, reference: laptop, relation: next_to, speed: slow}
  - id: cal-bk-12
    scene: scenes/simple_books.yaml
    voice: chatty
    tags: [one_of]
    holding: null
    context: []
    text: "pick up either of the blocks, I don't mind which"
    expect: {understood: true, ambiguous: false, command: pick_up}
  - id: cal-bk-13
    scene: scenes/simple_books.yaml
    voice: precise
    tags: [superlative, landmark]
    holding: null
    context: []
    text: "Pick up the block that is closest to the red book."
    expect: {understood: true, command: pick_up, object: yellow_block}
  - id: cal-bk-14
    scene: scenes/simple_books.yaml
    voice: polite
    tags: [pick_and_place, want, politeness]
    holding: null
    context: []
    text: "I'd like you to put the orange block on the laptop, if you would."
    expect: {understood: true, object: orange_block, reference: laptop, relation: 'on'}
  - id: cal-bx-01
    scene: scenes/simple_box.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "the bottle"
    expect: {understood: true, command: pick_up, object: bottle}
  - id: cal-bx-02
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [superlative, robot]
    holding: null
    context: []
    text: "pick up the blue block closest to you"
    expect: {understood: true, command: pick_up, object: block_a}
  - id: cal-bx-03
    scene: scenes/simple_box.yaml
    voice: careless
    tags: [superlative, speaker, contraction]
    holding: null
    context: []
    text: "grab the blue block thats closest 2 me"
    expect: {understood: true, command: pick_up, object: block_b}
  - id: cal-bx-04
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "pick up the blue block"
    expect: {ambiguous: true}
  - id: cal-bx-05
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [placement, container]
    holding: block_a
    context: []
    text: "put it in the box"
    expect: {understood: true, command: place, object: block_a, reference: box, relation: in}
  - id: cal-bx-06
    scene: scenes/simple_box.yaml
    voice: chatty
    tags: [placement, container, filler]
    holding: block_b
    context: []
    text: "right, and now just drop it in the bowl"
    expect: {understood: true, command: place, object: block_b, reference: bowl, relation: in}
  - id: cal-bx-07
    scene: scenes/simple_box.yaml
    voice: precise
    tags: [superlative, landmark]
    holding: null
    context: []
    text: "Pick up the blue block that is farther from the box."
    expect: {understood: true, command: pick_up, object: block_b}
  - id: cal-bx-08
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [pick_and_place, perspective, in_front_of]
    holding: null
    context: []
    text: "take the bottle and put it in front of the box, from my side"
    expect: {understood: true, object: bottle, reference: box, relation: in_front_of, perspective: speaker}
  - id: cal-bx-09
    scene: scenes/simple_box.yaml
    voice: terse
    tags: [placement, on_top]
    holding: block_a
    context: []
    text: "on top of the box"
    expect: {understood: true, command: place, object: block_a, reference: box, relation: 'on'}
  - id: cal-bx-10
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [absent_colour]
    holding: null
    context: []
    text: "pick up the red bowl"
    expect: {understood: false}
  - id: cal-bx-11
    scene: scenes/simple_box.yaml
    voice: polite
    tags: [politeness]
    holding: null
    context: []
    text: "Could I trouble you to pick up the bowl?"
    expect: {understood: true, command: pick_up, object: bowl}
  - id: cal-bx-12
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [keep, orientation]
    holding: bottle
    context: []
    text: "keep the bottle upright"
    expect: {understood: true, command: keep, orientation: upright}
  - id: cal-bx-13
    scene: scenes/simple_box.yaml
    voice: careless
    tags: [typo]
    holding: null
    context: []
    text: "pick up the bottel"
    expect: {understood: true, command: pick_up, object: bottle}
  - id: cal-cu-01
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [colour]
    holding: null
    context: []
    text: "pick up the red cup"
    expect: {understood: true, command: pick_up, object: red_cup}
  - id: cal-cu-02
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [relation, landmark]
    holding: null
    context: []
    text: "pick up the cup near the plate"
    expect: {understood: true, command: pick_up, object: white_cup}
  - id: cal-cu-03
    scene: scenes/simple_cups.yaml
    voice: terse
    tags: [ambiguous]
    holding: null
    context: []
    text: "the cup"
    expect: {ambiguous: true}
  - id: cal-cu-04
    scene: scenes/simple_cups.yaml
    voice: precise
    tags: [placement, orientation]
    holding: white_cup
    context: []
    text: "Put it on the plate and keep it upright."
    expect: {understood: true, object: white_cup, reference: plate, relation: 'on', orientation: upright}
  - id: cal-cu-05
    scene: scenes/simple_cups.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "grab the can"
    expect: {understood: true, command: pick_up, object: can}
  - id: cal-cu-06
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "pick up the cup on your left"
    expect: {understood: true, command: pick_up, object: red_cup}
  - id: cal-cu-07
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "pick up the cup on my left"
    expect: {understood: true, command: pick_up, object: white_cup}
  - id: cal-cu-08
    scene: scenes/simple_cups.yaml
    voice: precise
    tags: [placement, perspective]
    holding: red_cup
    context: []
    text: "Place it to the left of the can, my left."
    expect: {understood: true, command: place, object: red_cup, reference: can, relation: left_of, perspective: speaker}
  - id: cal-cu-09
    scene: scenes/simple_cups.yaml
    voice: polite
    tags: [absent_colour, question]
    holding: null
    context: []
    text: "could you get me the green cup?"
    expect: {understood: false}
  - id: cal-cu-10
    scene: scenes/simple_cups.yaml
    voice: chatty
    tags: [pick_and_place, setup, long]
    holding: null
    context: []
    text: "Hey, so, I spilled something over there earlier. Can you move the blue can onto the yellow plate for me?"
    expect: {understood: true, object: can, reference: plate, relation: 'on'}
  - id: cal-cu-11
    scene: scenes/simple_cups.yaml
    voice: careless
    tags: [typo, superlative, speaker, contraction]
    holding: null
    context: []
    text: "pick up teh cup thats farthest from me"
    expect: {understood: true, command: pick_up, object: white_cup}
  - id: cal-cu-12
    scene: scenes/simple_cups.yaml
    voice: terse
    tags: [stop]
    holding: can
    context: []
    text: "stop, stop"
    expect: {understood: true, command: stop}
  - id: cal-cu-13
    scene: scenes/simple_cups.yaml
    voice: precise
    tags: [pick_and_place, speed, colour]
    holding: null
    context: []
    text: "Pick up the red cup and place it on the yellow plate slowly."
    expect: {understood: true, object: red_cup, reference: plate, relation: 'on', speed: slow}
  - id: cal-de-01
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [colour]
    holding: null
    context: []
    text: "pick up the red block"
    expect: {understood: true, command: pick_up, object: red_block}
  - id: cal-de-02
    scene: scenes/simple_desk.yaml
    voice: terse
    tags: [colour, category]
    holding: null
    context: []
    text: "green can please"
    expect: {understood: true, command: pick_up, object: can}
  - id: cal-de-03
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [placement]
    holding: red_block
    context: []
    text: "put it on the book"
    expect: {understood: true, command: place, object: red_block, reference: book, relation: 'on'}
  - id: cal-de-04
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [negation]
    holding: red_block
    context: []
    text: "don't put it on the laptop"
    expect: {understood: true, negated: true, avoid: [laptop]}
  - id: cal-de-05
    scene: scenes/simple_desk.yaml
    voice: precise
    tags: [pick_and_place]
    holding: null
    context: []
    text: "Take the cup and put it on the laptop."
    expect: {understood: true, object: cup, reference: laptop, relation: 'on'}
  - id: cal-de-06
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [relation, landmark]
    holding: null
    context: []
    text: "pick up the can by the laptop"
    expect: {understood: true, command: pick_up, object: can}
  - id: cal-de-07
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [absent_object]
    holding: null
    context: []
    text: "pick up the blue block"
    expect: {understood: false}
  - id: cal-de-08
    scene: scenes/simple_desk.yaml
    voice: precise
    tags: [placement, distance, behind]
    holding: cup
    context: []
    text: "Place it 10 cm behind the book."
    expect: {understood: true, command: place, object: cup, reference: book, relation: behind, distance_m: 0.1}
  - id: cal-de-09
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [question, politeness]
    holding: null
    context: []
    text: "could you get me that cup? thanks"
    expect: {understood: true, command: pick_up, object: cup}
  - id: cal-de-10
    scene: scenes/simple_desk.yaml
    voice: careless
    tags: [move, distance, perspective]
    holding: can
    context: []
    text: "move it to the right 15 cm, my right"
    expect: {understood: true, command: move, direction: left, distance_m: 0.15}
  - id: cal-de-11
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [ordinal_past_end]
    holding: null
    context: []
    text: "pick up the second red block"
    expect: {understood: false}
  - id: cal-de-12
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [placement, in_front_of]
    holding: red_block
    context: []
    text: "put it in front of the cup"
    expect: {understood: true, command: place, object: red_block, reference: cup, relation: in_front_of}
  - id: cal-de-13
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [placement, in_front_of, perspective, filler]
    holding: red_block
    context: []
    text: "uh, the laptop's kind of in the way, so put it in front of the book instead, on my side"
    expect: {understood: true, command: place, object: red_block, reference: book, relation: in_front_of, perspective: speaker}
  - id: cal-ki-01
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [category]
    holding: null
    context: []
    text: "pick up the mug"
    expect: {understood: true, command: pick_up, object: mug}
  - id: cal-ki-02
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [pick_and_place, container]
    holding: null
    context: []
    text: "put the green block in the bowl"
    expect: {understood: true, object: green_block, reference: bowl, relation: in}
  - id: cal-ki-03
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [placement, speed]
    holding: mug
    context: []
    text: "put it on the plate, slowly please"
    expect: {understood: true, command: place, object: mug, reference: plate, relation: 'on', speed: slow}
  - id: cal-ki-04
    scene: scenes/simple_kitchen.yaml
    voice: terse
    tags: [keep, orientation]
    holding: bottle
    context: []
    text: "keep it upright"
    expect: {understood: true, command: keep, orientation: upright}
  - id: cal-ki-05
    scene: scenes/simple_kitchen.yaml
    voice: careless
    tags: [negative_selection, contraction]
    holding: null
    context: []
    text: "grab the green thing thats not the bottle"
    expect: {understood: true, command: pick_up, object: green_block}
  - id: cal-ki-06
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [absent_colour]
    holding: null
    context: []
    text: "pick up the yellow mug"
    expect: {understood: false}
  - id: cal-ki-07
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "pick up the bottle on my left"
    expect: {understood: true, command: pick_up, object: bottle}
  - id: cal-ki-08
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [placement, relation, filler]
    holding: mug
    context: []
    text: "yeah just put it down next to the bowl"
    expect: {understood: true, command: place, object: mug, reference: bowl, relation: next_to}
  - id: cal-ki-09
    scene: scenes/simple_kitchen.yaml
    voice: careless
    tags: [contraction]
    holding: null
    context: []
    text: "hand me the red mug pls"
    expect: {understood: true, command: pick_up, object: mug}
  - id: cal-ki-10
    scene: scenes/simple_kitchen.yaml
    voice: precise
    tags: [negation, person]
    holding: bottle
    context: []
    text: "Do not put it near the person."
    expect: {understood: true, negated: true, avoid: [person]}
  - id: cal-ki-11
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [release]
    holding: green_block
    context: []
    text: "release it"
    expect: {understood: true, command: release}
  - id: cal-ki-12
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [superlative, robot]
    holding: null
    context: []
    text: "pick up whatever is closest to you"
    expect: {understood: true, command: pick_up, object: green_block}
  - id: cal-ki-13
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [move, distance, perspective, politeness]
    holding: mug
    context: []
    text: "Would you mind moving it a little to the right, about 10 centimetres? Your right."
    expect: {understood: true, command: move, direction: right, distance_m: 0.1}
  - id: cal-tw-01
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [colour]
    holding: null
    context: []
    text: "pick up the green block"
    expect: {understood: true, command: pick_up, object: green_block}
  - id: cal-tw-02
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "pick up the block on my right"
    expect: {understood: true, command: pick_up, object: red_block}
  - id: cal-tw-03
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [perspective]
    holding: null
    context: []
    text: "pick up the block on your right"
    expect: {understood: true, command: pick_up, object: green_block}
  - id: cal-tw-04
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [ambiguous]
    holding: null
    context: []
    text: "pick up the block"
    expect: {ambiguous: true}
  - id: cal-tw-05
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [placement, container]
    holding: red_block
    context: []
    text: "put it in the box"
    expect: {understood: true, command: place, object: red_block, reference: box, relation: in}
  - id: cal-tw-06
    scene: scenes/simple_two_blocks.yaml
    voice: precise
    tags: [placement, distance, number_words]
    holding: green_block
    context: []
    text: "Put it 10 inches to the left of the red block."
    expect: {understood: true, command: place, object: green_block, reference: red_block, relation: left_of, distance_m: 0.254}
  - id: cal-tw-07
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [pick_and_place]
    holding: null
    context: []
    text: "pick up the red block and put it on the box"
    expect: {understood: true, object: red_block, reference: box, relation: 'on'}
  - id: cal-tw-08
    scene: scenes/simple_two_blocks.yaml
    voice: terse
    tags: [absent_colour]
    holding: null
    context: []
    text: "blue block"
    expect: {understood: false}
  - id: cal-tw-09
    scene: scenes/simple_two_blocks.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["pick up the red block"]
    text: "no, the other one"
    expect: {understood: true, command: pick_up, object: green_block}
  - id: cal-tw-10
    scene: scenes/simple_two_blocks.yaml
    voice: chatty
    tags: [move, distance, direction]
    holding: red_block
    context: []
    text: "now bring it towards me, say 20 cm"
    expect: {understood: true, command: move, direction: forward, distance_m: 0.2}
  - id: cal-tw-11
    scene: scenes/simple_two_blocks.yaml
    voice: careless
    tags: [negative_selection, contraction, filler]
    holding: null
    context: []
    text: "umm take the one that isnt red"
    expect: {understood: true, command: pick_up, object: green_block}
  - id: cal-tw-12
    scene: scenes/simple_two_blocks.yaml
    voice: polite
    tags: [placement, politeness]
    holding: green_block
    context: []
    text: "would you put it on the box for me?"
    expect: {understood: true, command: place, object: green_block, reference: box, relation: 'on'}
  - id: cal-tw-13
    scene: scenes/simple_two_blocks.yaml
    voice: careless
    tags: [typo, pick_and_place, on_top]
    holding: null
    context: []
    text: "put teh red block ontop of the box"
    expect: {understood: true, object: red_block, reference: box, relation: 'on'}
  - id: cal-tw-14
    scene: scenes/simple_two_blocks.yaml
    voice: chatty
    tags: [placement, speed]
    holding: green_block
    context: []
    text: "put it on the box, and be quick about it"
    expect: {understood: true, command: place, object: green_block, reference: box, relation: 'on', speed: fast}
  - id: cal-sg-01
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "pick up the third green block from my left"
    expect: {understood: true, command: pick_up, object: green_2}
  - id: cal-sg-02
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Take the green block third from your left."
    expect: {understood: true, command: pick_up, object: green_3}
  - id: cal-sg-03
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: terse
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "orange block nearest me"
    expect: {understood: true, command: pick_up, object: orange_1}
  - id: cal-sg-04
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: careless
    tags: [perspective, contraction]
    holding: null
    context: []
    text: "grab the blue 1 on my left"
    expect: {understood: true, command: pick_up, object: blue_2}
  - id: cal-sg-05
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: chatty
    tags: [only, filler]
    holding: null
    context: []
    text: "there's just one yellow block, right? yeah, pick that one up"
    expect: {understood: true, command: pick_up, object: yellow_1}
  - id: cal-sg-06
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: precise
    tags: [relation, nested, superlative, robot]
    holding: null
    context: []
    text: "Pick up the green block right beside the orange block that is nearest to you."
    expect: {understood: true, command: pick_up, object: green_3}
  - id: cal-sg-07
    scene: ../../scenarios/pick_second_green_from_your_right.yaml
    voice: plain
    tags: [ordinal_past_end, perspective]
    holding: null
    context: []
    text: "pick up the fifth green block from my right"
    expect: {understood: false}
  - id: cal-pl-01
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: plain
    tags: [placement]
    holding: cube
    context: []
    text: "put the cube on the table"
    expect: {understood: true, command: place, object: cube, reference: table, relation: 'on'}
  - id: cal-pl-02
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: chatty
    tags: [negation]
    holding: cube
    context: []
    text: "hey, keep it off the laptop, okay?"
    expect: {understood: true, negated: true, avoid: [laptop]}
  - id: cal-pl-03
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: plain
    tags: [placement, relation]
    holding: cube
    context: []
    text: "put it next to the laptop"
    expect: {understood: true, command: place, object: cube, reference: laptop, relation: next_to}
  - id: cal-pl-04
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: terse
    tags: [stop]
    holding: cube
    context: []
    text: "stop moving"
    expect: {understood: true, command: stop}
  - id: cal-pl-05
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: precise
    tags: [placement, distance, perspective]
    holding: cube
    context: []
    text: "Put it 30 cm to the left of the laptop, your left."
    expect: {understood: true, command: place, object: cube, reference: laptop, relation: left_of, perspective: robot, distance_m: 0.3}
  - id: cal-pl-06
    scene: ../../scenarios/put_cube_dont_put_on_laptop.yaml
    voice: careless
    tags: [release]
    holding: cube
    context: []
    text: "ok let it go"
    expect: {understood: true, command: release}
  - id: cal-cp-01
    scene: ../../scenarios/put_cup_upright.yaml
    voice: plain
    tags: [placement, colour]
    holding: cup
    context: []
    text: "set the cup down on the green plate"
    expect: {understood: true, command: place, object: cup, reference: plate, relation: 'on'}
  - id: cal-cp-02
    scene: ../../scenarios/put_cup_upright.yaml
    voice: polite
    tags: [keep, orientation, politeness]
    holding: cup
    context: []
    text: "please make sure it stays upright the whole way"
    expect: {understood: true, command: keep, orientation: upright}
  - id: cal-cp-03
    scene: ../../scenarios/put_cup_upright.yaml
    voice: terse
    tags: [move, distance, direction]
    holding: cup
    context: []
    text: "down 5 cm"
    expect: {understood: true, command: move, direction: down, distance_m: 0.05}
  - id: cal-cp-04
    scene: ../../scenarios/put_cup_upright.yaml
    voice: plain
    tags: [placement, orientation]
    holding: cup
    context: []
    text: "put it on the plate upside down"
    expect: {understood: true, command: place, object: cup, reference: plate, relation: 'on', orientation: upside_down}
  - id: cal-cp-05
    scene: ../../scenarios/put_cup_upright.yaml
    voice: precise
    tags: [move, distance, number_words, perspective]
    holding: cup
    context: []
    text: "Move it left by half a metre, my left."
    expect: {understood: true, command: move, direction: right, distance_m: 0.5}
  - id: cal-cp-06
    scene: ../../scenarios/put_cup_upright.yaml
    voice: plain
    tags: [absent_colour]
    holding: cup
    context: []
    text: "put it on the red plate"
    expect: {understood: false}
  - id: cal-cp-07
    scene: ../../scenarios/put_cup_upright.yaml
    voice: plain
    tags: [placement, orientation]
    holding: cup
    context: []
    text: "lay it down on its side on the plate"
    expect: {understood: true, command: place, object: cup, reference: plate, relation: 'on', orientation: sideways}
  - id: cal-rc-01
    scene: ../../scenarios/pick_red_not_near_cup_in_clutter.yaml
    voice: plain
    tags: [negative_selection, relation]
    holding: null
    context: []
    text: "pick up the red block that's far from the cup"
    expect: {understood: true, command: pick_up, object: red_2}
  - id: cal-rc-02
    scene: ../../scenarios/pick_red_not_near_cup_in_clutter.yaml
    voice: terse
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "yellow block closest to me"
    expect: {understood: true, command: pick_up, object: yellow_2}
  - id: cal-rc-03
    scene: ../../scenarios/pick_red_not_near_cup_in_clutter.yaml
    voice: precise
    tags: [relation, in_front_of, perspective]
    holding: null
    context: []
    text: "Pick up the red block in front of the cup, on my side of it."
    expect: {understood: true, command: pick_up, object: red_3}
  - id: cal-rc-04
    scene: ../../scenarios/pick_red_not_near_cup_in_clutter.yaml
    voice: careless
    tags: [perspective, contraction]
    holding: null
    context: []
    text: "blue block on ur left"
    expect: {understood: true, command: pick_up, object: blue_2}
  - id: cal-rc-05
    scene: ../../scenarios/pick_red_not_near_cup_in_clutter.yaml
    voice: plain
    tags: [ambiguous, relation]
    holding: null
    context: []
    text: "pick up the red block next to the cup"
    expect: {ambiguous: true}
  - id: cal-rc-06
    scene: ../../scenarios/pick_red_not_near_cup_in_clutter.yaml
    voice: plain
    tags: [superlative, robot]
    holding: null
    context: []
    text: "pick up the yellow block nearest the robot"
    expect: {understood: true, command: pick_up, object: yellow_1}
  - id: cal-rc-07
    scene: ../../scenarios/pick_red_not_near_cup_in_clutter.yaml
    voice: polite
    tags: [placement, relation, politeness]
    holding: red_2
    context: []
    text: "could you put it right next to the cup, please"
    expect: {understood: true, command: place, object: red_2, reference: cup, relation: next_to}
  - id: cal-bp-01
    scene: ../../scenarios/pick_blue_next_to_plate_in_clutter.yaml
    voice: plain
    tags: [relation, on_top]
    holding: null
    context: []
    text: "pick up the green block on the plate"
    expect: {understood: true, command: pick_up, object: green_4}
  - id: cal-bp-02
    scene: ../../scenarios/pick_blue_next_to_plate_in_clutter.yaml
    voice: precise
    tags: [relative_clause, relation]
    holding: null
    context: []
    text: "Pick up the blue block that is next to the plate."
    expect: {understood: true, command: pick_up, object: blue_3}
  - id: cal-bp-03
    scene: ../../scenarios/pick_blue_next_to_plate_in_clutter.yaml
    voice: careless
    tags: [superlative, speaker, contraction]
    holding: null
    context: []
    text: "red 1 closest 2 me"
    expect: {understood: true, command: pick_up, object: red_4}
  - id: cal-bp-04
    scene: ../../scenarios/pick_blue_next_to_plate_in_clutter.yaml
    voice: polite
    tags: [politeness, superlative, robot]
    holding: null
    context: []
    text: "Would you grab the green block closest to you, please?"
    expect: {understood: true, command: pick_up, object: green_1}
  - id: cal-bp-05
    scene: ../../scenarios/pick_blue_next_to_plate_in_clutter.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "pick up the blue block on my far left"
    expect: {understood: true, command: pick_up, object: blue_4}
  - id: cal-bp-06
    scene: ../../scenarios/pick_blue_next_to_plate_in_clutter.yaml
    voice: plain
    tags: [placement]
    holding: blue_3
    context: []
    text: "put it on the plate"
    expect: {understood: true, command: place, object: blue_3, reference: plate, relation: 'on'}
