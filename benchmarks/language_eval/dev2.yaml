# dev2: a second fresh dev set of human-style commands for the grounding (issue 10, "Measure it").
#
# Written by hand by one helper session ("freshset") on 2026-12-16, for the grounding helpers to look at
# and tune on, alongside dev.yaml: it is a dev set, never a test set. Rules it was written under: the
# writer did not open or grep anything under dgg_drake/grounding/ (corpus generator, lexicon, parser,
# model), the grounding tests, benchmarks/bench_grounding.py, docs/evaluation.md, or the existing item
# files (dev.yaml, test.yaml, calibration.yaml); it grounded no item with the Grounder or
# `dgg-drake ground` and did not run the grounding benchmark. It read only README.md here (item format,
# voices, frames), check_items.py, the scene files, dgg_drake/scenario.py, the paper and the README's
# "What you can say". Every expected object was worked out from the scene geometry with a scratch
# script kept outside the repository and checked a second time against the scene. Three scenes were
# made new for this set (scenes/fresh_ring.yaml, fresh_stacks.yaml, fresh_clusters.yaml: a ring around
# a bowl, stacks of blocks, clusters), so that it also tests layouts nobody tuned on.
# Item format, fields and frames: README.md ("Item format", "What a scorer must know"). The speaker
# stands at (1.6, 0, 1.6) facing the robot: the speaker's left is -y, "closest to me" is the +x side,
# "top"/"at the back" in the speaker's words is the robot's side of the table.
items:
  - id: d2-001
    scene: scenes/fresh_ring.yaml
    voice: terse
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "red block closest to me"
    expect: {understood: true, command: pick_up, object: q02}
  - id: d2-002
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [negative, group]
    holding: null
    context: []
    text: "Pick up the red block that's not part of the circle."
    expect: {understood: true, command: pick_up, object: q13}
  - id: d2-003
    scene: scenes/fresh_ring.yaml
    voice: chatty
    tags: [setup, relative_clause]
    holding: null
    context: []
    text: "So there's a bowl in the middle with blocks all the way around it. Grab the green one on the side that's facing me."
    expect: {understood: true, command: pick_up, object: q09}
  - id: d2-004
    scene: scenes/fresh_ring.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the second red block, counting from my left."
    expect: {understood: true, command: pick_up, object: q08}
  - id: d2-005
    scene: scenes/fresh_ring.yaml
    voice: careless
    tags: [typo, ordinal, perspective]
    holding: null
    context: []
    text: "grab teh 4th red one from ur left"
    expect: {understood: true, command: pick_up, object: q13}
  - id: d2-006
    scene: scenes/fresh_ring.yaml
    voice: polite
    tags: [relation, superlative]
    holding: null
    context: []
    text: "Could you please hand me the yellow block that's nearest to the cup?"
    expect: {understood: true, command: pick_up, object: q11}
  - id: d2-007
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [picture_plane, group]
    holding: null
    context: []
    text: "Pick up the block at the top of the ring."
    expect: {understood: true, command: pick_up, object: q06}
  - id: d2-008
    scene: scenes/fresh_ring.yaml
    voice: terse
    tags: [picture_plane, group]
    holding: null
    context: []
    text: "bottom block of the circle"
    expect: {understood: true, command: pick_up, object: q02}
  - id: d2-009
    scene: scenes/fresh_ring.yaml
    voice: chatty
    tags: [filler, superlative, speaker]
    holding: null
    context: []
    text: "um okay so, uh, the blue one that's closest to me, can you grab that"
    expect: {understood: true, command: pick_up, object: q03}
  - id: d2-010
    scene: scenes/fresh_ring.yaml
    voice: precise
    tags: [region, perspective]
    holding: null
    context: []
    text: "Pick up the yellow block in the corner on my left, the one nearest to me."
    expect: {understood: true, command: pick_up, object: q10}
  - id: d2-011
    scene: scenes/fresh_ring.yaml
    voice: careless
    tags: [typo, perspective]
    holding: null
    context: []
    text: "pik up the yelow block on my rigth"
    expect: {understood: true, command: pick_up, object: q11}
  - id: d2-012
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [between, speaker]
    holding: null
    context: []
    text: "Pick up the block between the bowl and me."
    expect: {understood: true, command: pick_up, object: q02}
  - id: d2-013
    scene: scenes/fresh_ring.yaml
    voice: polite
    tags: [between, question]
    holding: null
    context: []
    text: "Would you mind picking up the block that sits between the bowl and you?"
    expect: {understood: true, command: pick_up, object: q06}
  - id: d2-014
    scene: scenes/fresh_ring.yaml
    voice: terse
    tags: [negative]
    holding: null
    context: []
    text: "green block, not the one near me"
    expect: {understood: true, command: pick_up, object: q06}
  - id: d2-015
    scene: scenes/fresh_ring.yaml
    voice: chatty
    tags: [setup, superlative, speaker]
    holding: null
    context: []
    text: "You see the two yellow blocks? I want the one that's farther away from me."
    expect: {understood: true, command: pick_up, object: q11}
  - id: d2-016
    scene: scenes/fresh_ring.yaml
    voice: precise
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "Pick up the rightmost blue block from your point of view."
    expect: {understood: true, command: pick_up, object: q07}
  - id: d2-017
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [placement]
    holding: q13
    context: []
    text: "Put it in the bowl."
    expect: {understood: true, command: place, object: q13, reference: q01, relation: in}
  - id: d2-018
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [pick_and_place, perspective]
    holding: null
    context: []
    text: "Pick up the red block on my right and put it in the bowl."
    expect: {understood: true, object: q04, reference: q01, relation: in}
  - id: d2-019
    scene: scenes/fresh_ring.yaml
    voice: careless
    tags: [placement, typo]
    holding: q02
    context: []
    text: "put it next 2 the green cup"
    expect: {understood: true, command: place, object: q02, reference: q12, relation: next_to}
  - id: d2-020
    scene: scenes/fresh_ring.yaml
    voice: precise
    tags: [placement, distance, perspective, number_words]
    holding: q09
    context: []
    text: "Place it ten centimetres to the left of the cup, left from where I'm standing."
    expect: {understood: true, command: place, object: q09, reference: q12, relation: left_of, perspective: speaker, distance_m: 0.1}
  - id: d2-021
    scene: scenes/fresh_ring.yaml
    voice: polite
    tags: [speed, placement]
    holding: q04
    context: []
    text: "Please go slowly while you carry it over to the yellow block near me."
    expect: {understood: true, object: q04, reference: q10, speed: slow}
  - id: d2-022
    scene: scenes/fresh_ring.yaml
    voice: chatty
    tags: [conversation, correction, superlative]
    holding: null
    context: ["can you pick up the green block"]
    text: "oh sorry, I mean the one closer to me"
    expect: {understood: true, command: pick_up, object: q09}
  - id: d2-023
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["Pick up the yellow block near the cup."]
    text: "no, the other one"
    expect: {understood: true, command: pick_up, object: q10}
  - id: d2-024
    scene: scenes/fresh_ring.yaml
    voice: careless
    tags: [conversation, placement]
    holding: q13
    context: ["take the red block closest to you"]
    text: "now drop it in the bowl"
    expect: {understood: true, command: place, object: q13, reference: q01, relation: in}
  - id: d2-025
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "Pick up the purple block."
    expect: {understood: false}
  - id: d2-026
    scene: scenes/fresh_ring.yaml
    voice: polite
    tags: [abstain, absent_object]
    holding: null
    context: []
    text: "Could you hand me the bottle next to the bowl, please?"
    expect: {understood: false}
  - id: d2-027
    scene: scenes/fresh_ring.yaml
    voice: precise
    tags: [abstain, ordinal_past_end]
    holding: null
    context: []
    text: "Take the fifth blue block from my left."
    expect: {understood: false}
  - id: d2-028
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [abstain, ambiguous, perspective]
    holding: null
    context: []
    text: "Pick up the blue block on my right."
    expect: {ambiguous: true}
  - id: d2-029
    scene: scenes/fresh_ring.yaml
    voice: terse
    tags: [abstain, ambiguous]
    holding: null
    context: []
    text: "the green one"
    expect: {ambiguous: true}
  - id: d2-030
    scene: scenes/fresh_ring.yaml
    voice: terse
    tags: [stop]
    holding: null
    context: []
    text: "stop!"
    expect: {understood: true, command: stop}
  - id: d2-031
    scene: scenes/fresh_ring.yaml
    voice: careless
    tags: [release]
    holding: q02
    context: []
    text: "ok let go of it"
    expect: {understood: true, command: release}
  - id: d2-032
    scene: scenes/fresh_ring.yaml
    voice: chatty
    tags: [long, setup, perspective, negative]
    holding: null
    context: []
    text: "Alright, so here's the thing, I'm trying to sort these out by colour and I've already got the reds where I want them, except for one. There's a red block that isn't part of the ring around the bowl; it's sitting way off near the corner on your right-hand side. Could you pick that one up for me?"
    expect: {understood: true, command: pick_up, object: q13}
  - id: d2-033
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [move, number_words, distance]
    holding: q10
    context: []
    text: "Move it twenty centimetres towards yourself."
    expect: {understood: true, command: move, object: q10, direction: back, distance_m: 0.2}
  - id: d2-034
    scene: scenes/fresh_ring.yaml
    voice: careless
    tags: [move, fraction, perspective]
    holding: q06
    context: []
    text: "slide it half a foot to my right"
    expect: {understood: true, command: move, object: q06, perspective: speaker, direction: left, distance_m: 0.1524}
  - id: d2-035
    scene: scenes/fresh_ring.yaml
    voice: polite
    tags: [orientation]
    holding: q12
    context: []
    text: "Please keep the cup upright while you move it."
    expect: {understood: true, command: keep, object: q12, orientation: upright}
  - id: d2-036
    scene: scenes/fresh_ring.yaml
    voice: polite
    tags: [question, region, superlative]
    holding: null
    context: []
    text: "could you hand me the yellow block in the corner closest to you?"
    expect: {understood: true, command: pick_up, object: q11}
  - id: d2-037
    scene: scenes/fresh_ring.yaml
    voice: precise
    tags: [unattributed_perspective, superlative]
    holding: null
    context: []
    text: "Pick up the leftmost red block."
    expect: {understood: true, command: pick_up, object: q13}
  - id: d2-038
    scene: scenes/fresh_ring.yaml
    voice: chatty
    tags: [negated, placement]
    holding: q04
    context: []
    text: "hmm, put it down somewhere, just not in the bowl okay?"
    expect: {understood: true, command: place, object: q04, negated: true, avoid: [q01]}
  - id: d2-039
    scene: scenes/fresh_stacks.yaml
    voice: terse
    tags: [stacking, superlative]
    holding: null
    context: []
    text: "top block of the tall stack"
    expect: {understood: true, command: pick_up, object: s05}
  - id: d2-040
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [stacking, relation]
    holding: null
    context: []
    text: "Pick up the red block that's under the green one."
    expect: {understood: true, command: pick_up, object: s03}
  - id: d2-041
    scene: scenes/fresh_stacks.yaml
    voice: precise
    tags: [stacking, superlative, speaker]
    holding: null
    context: []
    text: "Take the block on top of the stack nearest to me."
    expect: {understood: true, command: pick_up, object: s07}
  - id: d2-042
    scene: scenes/fresh_stacks.yaml
    voice: chatty
    tags: [setup, stacking, perspective]
    holding: null
    context: []
    text: "There are three little towers here. The short one on my right, take the block off the top of it."
    expect: {understood: true, command: pick_up, object: s02}
  - id: d2-043
    scene: scenes/fresh_stacks.yaml
    voice: careless
    tags: [typo, stacking]
    holding: null
    context: []
    text: "grab the blu block on top of the box"
    expect: {understood: true, command: pick_up, object: s13}
  - id: d2-044
    scene: scenes/fresh_stacks.yaml
    voice: polite
    tags: [negative, group, stacking]
    holding: null
    context: []
    text: "Could you please pick up the green block that isn't part of a stack?"
    expect: {understood: true, command: pick_up, object: s08}
  - id: d2-045
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "Pick up the blue block closest to me."
    expect: {understood: true, command: pick_up, object: s06}
  - id: d2-046
    scene: scenes/fresh_stacks.yaml
    voice: chatty
    tags: [conversation, correction, stacking]
    holding: null
    context: ["pick up the red block on the top of a stack"]
    text: "the one nearer to you"
    expect: {understood: true, command: pick_up, object: s02}
  - id: d2-047
    scene: scenes/fresh_stacks.yaml
    voice: precise
    tags: [ordinal, stacking]
    holding: null
    context: []
    text: "Pick up the second block from the bottom of the tallest stack."
    expect: {understood: true, command: pick_up, object: s04}
  - id: d2-048
    scene: scenes/fresh_stacks.yaml
    voice: terse
    tags: [stacking]
    holding: null
    context: []
    text: "middle block, three-high stack"
    expect: {understood: true, command: pick_up, object: s04}
  - id: d2-049
    scene: scenes/fresh_stacks.yaml
    voice: careless
    tags: [group, typo]
    holding: null
    context: []
    text: "the red one thats sitting by itself"
    expect: {understood: true, command: pick_up, object: s10}
  - id: d2-050
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [placement, stacking]
    holding: s10
    context: []
    text: "Put it on top of the green block near me."
    expect: {understood: true, command: place, object: s10, reference: s08, relation: 'on'}
  - id: d2-051
    scene: scenes/fresh_stacks.yaml
    voice: polite
    tags: [placement]
    holding: s09
    context: []
    text: "Would you put it on the plate, please?"
    expect: {understood: true, command: place, object: s09, reference: s11, relation: 'on'}
  - id: d2-052
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [pick_and_place, stacking]
    holding: null
    context: []
    text: "Take the blue block off the box and put it on the plate."
    expect: {understood: true, object: s13, reference: s11, relation: 'on'}
  - id: d2-053
    scene: scenes/fresh_stacks.yaml
    voice: precise
    tags: [placement, distance, perspective]
    holding: s08
    context: []
    text: "Place it 15 cm in front of the box, in front from my side."
    expect: {understood: true, command: place, object: s08, reference: s12, relation: in_front_of, perspective: speaker, distance_m: 0.15}
  - id: d2-054
    scene: scenes/fresh_stacks.yaml
    voice: careless
    tags: [placement, distance, perspective]
    holding: s02
    context: []
    text: "put it 2 inches left of the plate, ur left"
    expect: {understood: true, command: place, object: s02, reference: s11, relation: left_of, perspective: robot, distance_m: 0.0508}
  - id: d2-055
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "Grab the orange block on the stack."
    expect: {understood: false}
  - id: d2-056
    scene: scenes/fresh_stacks.yaml
    voice: chatty
    tags: [abstain, absent_object]
    holding: null
    context: []
    text: "okay can you pick up the can that's behind the tower"
    expect: {understood: false}
  - id: d2-057
    scene: scenes/fresh_stacks.yaml
    voice: precise
    tags: [abstain, ordinal_past_end, stacking]
    holding: null
    context: []
    text: "Take the fourth block from the bottom of the tall stack."
    expect: {understood: false}
  - id: d2-058
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [abstain, ambiguous, stacking]
    holding: null
    context: []
    text: "Pick up the red block on top."
    expect: {ambiguous: true}
  - id: d2-059
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [stacking]
    holding: null
    context: []
    text: "Grab the blue block at the bottom of a stack."
    expect: {understood: true, command: pick_up, object: s06}
  - id: d2-060
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [relation]
    holding: null
    context: []
    text: "Pick up the red block beside the box."
    expect: {understood: true, command: pick_up, object: s03}
  - id: d2-061
    scene: scenes/fresh_stacks.yaml
    voice: chatty
    tags: [long, stacking, pick_and_place, perspective]
    holding: null
    context: []
    text: "Okay, I've been building little towers and I messed one up. The tall one in the middle, the one with three blocks, has the wrong colour on top. Could you take that top block off and set it down on the plate over on my right?"
    expect: {understood: true, object: s05, reference: s11, relation: 'on'}
  - id: d2-062
    scene: scenes/fresh_stacks.yaml
    voice: polite
    tags: [speed]
    holding: s05
    context: []
    text: "Please slow down when you get near the plate."
    expect: {understood: true, speed: slow}
  - id: d2-063
    scene: scenes/fresh_stacks.yaml
    voice: careless
    tags: [speed]
    holding: s07
    context: []
    text: "u can go faster now"
    expect: {understood: true, speed: fast}
  - id: d2-064
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [orientation]
    holding: s13
    context: []
    text: "Keep it upside down."
    expect: {understood: true, command: keep, orientation: upside_down}
  - id: d2-065
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [conversation, placement, group]
    holding: s13
    context: ["pick up the blue block on the box"]
    text: "and put it on top of the red one by itself"
    expect: {understood: true, command: place, object: s13, reference: s10, relation: 'on'}
  - id: d2-066
    scene: scenes/fresh_stacks.yaml
    voice: chatty
    tags: [conversation, correction, stacking, perspective]
    holding: null
    context: ["grab the green block by itself"]
    text: "wait, no, the green one at the very bottom of the stack on your left"
    expect: {understood: true, command: pick_up, object: s01}
  - id: d2-067
    scene: scenes/fresh_stacks.yaml
    voice: polite
    tags: [question, stacking]
    holding: null
    context: []
    text: "Can you get me the block that's sitting on the red one in the tall stack?"
    expect: {understood: true, command: pick_up, object: s04}
  - id: d2-068
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [ordinal, number_words, stacking]
    holding: null
    context: []
    text: "pick up the third block from the bottom in the tallest stack"
    expect: {understood: true, command: pick_up, object: s05}
  - id: d2-069
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [move, distance, number_words]
    holding: s02
    context: []
    text: "move it up a bit, like five centimeters"
    expect: {understood: true, command: move, object: s02, direction: up, distance_m: 0.05}
  - id: d2-070
    scene: scenes/fresh_stacks.yaml
    voice: careless
    tags: [negative, region]
    holding: null
    context: []
    text: "not the blue one on the box, the other blue one by the corner"
    expect: {understood: true, command: pick_up, object: s09}
  - id: d2-071
    scene: scenes/fresh_stacks.yaml
    voice: precise
    tags: [superlative, group, speaker]
    holding: null
    context: []
    text: "Of the blocks that aren't stacked, pick up the one furthest from me."
    expect: {understood: true, command: pick_up, object: s09}
  - id: d2-072
    scene: scenes/fresh_stacks.yaml
    voice: terse
    tags: [release]
    holding: s05
    context: []
    text: "drop it"
    expect: {understood: true, command: release}
  - id: d2-073
    scene: scenes/fresh_stacks.yaml
    voice: terse
    tags: [stop]
    holding: null
    context: []
    text: "wait stop stop"
    expect: {understood: true, command: stop}
  - id: d2-074
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [abstain, ambiguous, placement]
    holding: s09
    context: []
    text: "Put it on the block."
    expect: {ambiguous: true}
  - id: d2-075
    scene: scenes/fresh_clusters.yaml
    voice: terse
    tags: [group]
    holding: null
    context: []
    text: "lone blue block"
    expect: {understood: true, command: pick_up, object: c09}
  - id: d2-076
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [group]
    holding: null
    context: []
    text: "Pick up the orange block in the middle of the row of three."
    expect: {understood: true, command: pick_up, object: c06}
  - id: d2-077
    scene: scenes/fresh_clusters.yaml
    voice: precise
    tags: [group, superlative, speaker]
    holding: null
    context: []
    text: "In the square of four blocks, pick up the blue one that's closer to me."
    expect: {understood: true, command: pick_up, object: c03}
  - id: d2-078
    scene: scenes/fresh_clusters.yaml
    voice: chatty
    tags: [setup, group, superlative]
    holding: null
    context: []
    text: "There's a little square of four blocks over on my right. Grab the orange one in the back corner of it, furthest from me."
    expect: {understood: true, command: pick_up, object: c01}
  - id: d2-079
    scene: scenes/fresh_clusters.yaml
    voice: careless
    tags: [typo, stacking]
    holding: null
    context: []
    text: "get the orang block on the book"
    expect: {understood: true, command: pick_up, object: c12}
  - id: d2-080
    scene: scenes/fresh_clusters.yaml
    voice: polite
    tags: [superlative, relation]
    holding: null
    context: []
    text: "Would you mind grabbing the blue block that's closest to the mug?"
    expect: {understood: true, command: pick_up, object: c05}
  - id: d2-081
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [ordinal, perspective, group]
    holding: null
    context: []
    text: "Pick up the first blue block from my left in the row of three."
    expect: {understood: true, command: pick_up, object: c05}
  - id: d2-082
    scene: scenes/fresh_clusters.yaml
    voice: precise
    tags: [group, perspective]
    holding: null
    context: []
    text: "In the line of three blocks, take the one on the end to your left."
    expect: {understood: true, command: pick_up, object: c07}
  - id: d2-083
    scene: scenes/fresh_clusters.yaml
    voice: careless
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "grab the 2nd blue block from my left"
    expect: {understood: true, command: pick_up, object: c07}
  - id: d2-084
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "Pick up the orange block nearest to me."
    expect: {understood: true, command: pick_up, object: c06}
  - id: d2-085
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [region, unattributed_perspective]
    holding: null
    context: []
    text: "Grab the orange block in the back left corner."
    expect: {understood: true, command: pick_up, object: c08}
  - id: d2-086
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [negative, group]
    holding: null
    context: []
    text: "Pick up the orange block that isn't near anything else."
    expect: {understood: true, command: pick_up, object: c08}
  - id: d2-087
    scene: scenes/fresh_clusters.yaml
    voice: chatty
    tags: [pick_and_place, perspective]
    holding: null
    context: []
    text: "so the orange block on its own at the back, on my left, pick it up and drop it into the mug"
    expect: {understood: true, object: c08, reference: c10, relation: in}
  - id: d2-088
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [placement]
    holding: c05
    context: []
    text: "put it on the book"
    expect: {understood: true, command: place, object: c05, reference: c11, relation: 'on'}
  - id: d2-089
    scene: scenes/fresh_clusters.yaml
    voice: careless
    tags: [placement, distance, perspective]
    holding: c06
    context: []
    text: "set it down about 10 cm to the right of the can, your right"
    expect: {understood: true, command: place, object: c06, reference: c13, relation: right_of, perspective: robot, distance_m: 0.1}
  - id: d2-090
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [placement, between]
    holding: c09
    context: []
    text: "Put it between the mug and the can."
    expect: {understood: true, command: place, object: c09, relation: between}
  - id: d2-091
    scene: scenes/fresh_clusters.yaml
    voice: chatty
    tags: [conversation, perspective]
    holding: null
    context: ["pick up the blue block in the line of three"]
    text: "the one on my left"
    expect: {understood: true, command: pick_up, object: c05}
  - id: d2-092
    scene: scenes/fresh_clusters.yaml
    voice: chatty
    tags: [conversation, correction]
    holding: null
    context: ["grab the orange block on the book"]
    text: "no wait, not that one, the orange one in the middle of the row"
    expect: {understood: true, command: pick_up, object: c06}
  - id: d2-093
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [conversation, placement]
    holding: c13
    context: ["pick up the red can"]
    text: "put it next to the mug"
    expect: {understood: true, command: place, object: c13, reference: c10, relation: next_to}
  - id: d2-094
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "pick up the green block"
    expect: {understood: false}
  - id: d2-095
    scene: scenes/fresh_clusters.yaml
    voice: polite
    tags: [abstain, absent_object]
    holding: null
    context: []
    text: "Could you hand me the red block?"
    expect: {understood: false}
  - id: d2-096
    scene: scenes/fresh_clusters.yaml
    voice: precise
    tags: [abstain, ordinal_past_end]
    holding: null
    context: []
    text: "Pick up the sixth orange block from my left."
    expect: {understood: false}
  - id: d2-097
    scene: scenes/fresh_clusters.yaml
    voice: terse
    tags: [abstain, ambiguous, group]
    holding: null
    context: []
    text: "orange block in the square"
    expect: {ambiguous: true}
  - id: d2-098
    scene: scenes/fresh_clusters.yaml
    voice: careless
    tags: [abstain, nonsense]
    holding: null
    context: []
    text: "flibber the wobbly quant"
    expect: {understood: false}
  - id: d2-099
    scene: scenes/fresh_clusters.yaml
    voice: precise
    tags: [long, setup, group, perspective]
    holding: null
    context: []
    text: "There are two groups of blocks on the table: a square of four on my right near you, and a row of three close to me. I'd like the blue block from the square, specifically the one that's farther from me and closer to the edge of the table on my right."
    expect: {understood: true, command: pick_up, object: c02}
  - id: d2-100
    scene: scenes/fresh_clusters.yaml
    voice: polite
    tags: [question]
    holding: null
    context: []
    text: "could you pass me the mug?"
    expect: {understood: true, command: pick_up, object: c10}
  - id: d2-101
    scene: scenes/fresh_clusters.yaml
    voice: polite
    tags: [speed, placement]
    holding: c12
    context: []
    text: "carefully and slowly, put it in the mug please"
    expect: {understood: true, command: place, object: c12, reference: c10, relation: in, speed: slow}
  - id: d2-102
    scene: scenes/fresh_clusters.yaml
    voice: chatty
    tags: [orientation]
    holding: c10
    context: []
    text: "don't tip the mug over, keep it upright the whole way"
    expect: {understood: true, command: keep, object: c10, orientation: upright}
  - id: d2-103
    scene: scenes/fresh_clusters.yaml
    voice: careless
    tags: [move, distance]
    holding: c07
    context: []
    text: "move it 3 inches closer to me"
    expect: {understood: true, command: move, object: c07, direction: forward, distance_m: 0.0762}
  - id: d2-104
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [move, distance, number_words, perspective]
    holding: c03
    context: []
    text: "Shift it a little to your right, maybe four centimetres."
    expect: {understood: true, command: move, object: c03, perspective: robot, direction: right, distance_m: 0.04}
  - id: d2-105
    scene: scenes/fresh_clusters.yaml
    voice: chatty
    tags: [filler, stacking]
    holding: null
    context: []
    text: "yeah so uh the orange block on the book, yeah that one, pick it up"
    expect: {understood: true, command: pick_up, object: c12}
  - id: d2-106
    scene: scenes/fresh_clusters.yaml
    voice: polite
    tags: [group, perspective]
    holding: null
    context: []
    text: "If it's not too much trouble, I'd love the blue block at the far right end of the line, my right."
    expect: {understood: true, command: pick_up, object: c07}
  - id: d2-107
    scene: scenes/fresh_clusters.yaml
    voice: precise
    tags: [group, perspective]
    holding: null
    context: []
    text: "Pick up the blue block on the right side of the square, right from where I stand."
    expect: {understood: true, command: pick_up, object: c02}
  - id: d2-108
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [abstain, ambiguous, speaker]
    holding: null
    context: []
    text: "Pick up the blue block near me."
    expect: {ambiguous: true}
