# dev2: a second fresh dev set of human-style commands for the grounding (issue 10, "Measure it").
#
# Written by hand by one helper session ("freshset") on 2026-12-16, for the grounding helpers to look at
# and tune on, alongside dev.yaml: it is a dev set, never a test set. Rules it was written under: the
# writer did not open or grep anything under dgg_drake/grounding/ (corpus generator, lexicon, parser,
# model), the grounding tests, benchmarks/bench_grounding.py, docs/evaluation.md, or the existing item
# files (dev.yaml, test.yaml, calibration.yaml); it grounded no item with the Grounder or
# `dgg-drake ground` and did not run the grounding benchmark. It read only README.md here (item format,
# voices, frames), check_items.py, the scene files, dgg_drake/scenario.py and the list of colours and
# categories in dgg_drake/vocabulary.py. Every expected object was worked out from the scene geometry
# with a scratch script kept outside the repository and checked a second time against the scene.
# Three scenes were made new for this set (scenes/fresh_ring.yaml, fresh_stacks.yaml,
# fresh_clusters.yaml: a ring around a bowl, stacks of blocks, clusters), so that it also tests layouts
# nobody tuned on; 126 of the 331 items use them.
# Item format, fields and frames: README.md ("Item format", "What a scorer must know"). The speaker
# stands at (1.6, 0, 1.6) facing the robot: the speaker's left is -y, "closest to me" is the +x side,
# "top"/"at the back" in the speaker's words is the robot's side of the table. Tags are free words for
# slicing results; items tagged `abstain` (43) are ones the robot should not act on.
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
    tags: [negative, group, relative_clause]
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
    tags: [relation, superlative, relative_clause]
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
    tags: [filler, superlative, speaker, relative_clause]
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
    tags: [between, question, relative_clause]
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
    tags: [setup, superlative, speaker, relative_clause]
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
    tags: [conversation, correction, superlative, filler]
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
    tags: [release, filler]
    holding: q02
    context: []
    text: "ok let go of it"
    expect: {understood: true, command: release}
  - id: d2-032
    scene: scenes/fresh_ring.yaml
    voice: chatty
    tags: [long, setup, perspective, negative, relative_clause]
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
    tags: [negated, placement, filler]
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
    tags: [stacking, relation, relative_clause]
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
    tags: [negative, group, stacking, relative_clause]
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
    tags: [group, typo, relative_clause]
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
    tags: [abstain, absent_object, relative_clause]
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
    tags: [question, stacking, relative_clause]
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
    tags: [group, superlative, speaker, relative_clause]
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
    tags: [superlative, relation, relative_clause]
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
    tags: [negative, group, relative_clause]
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
    tags: [long, setup, group, perspective, relative_clause]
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
  - id: d2-109
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [group]
    holding: null
    context: []
    text: "lone green block"
    expect: {understood: true, command: pick_up, object: g05}
  - id: d2-110
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [group, relation, relative_clause]
    holding: null
    context: []
    text: "Pick up the blue block that's surrounded by red ones."
    expect: {understood: true, command: pick_up, object: g09}
  - id: d2-111
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [group, negative, relative_clause]
    holding: null
    context: []
    text: "Could you grab the yellow block that isn't part of the pair?"
    expect: {understood: true, command: pick_up, object: g08}
  - id: d2-112
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [setup, group, superlative, perspective, relative_clause]
    holding: null
    context: []
    text: "See the bunch of green blocks? Take the one in that bunch that's closest to me and furthest to my left."
    expect: {understood: true, command: pick_up, object: g02}
  - id: d2-113
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [group, perspective, relative_clause]
    holding: null
    context: []
    text: "Of the two yellow blocks that are side by side, pick up the one on your right."
    expect: {understood: true, command: pick_up, object: g06}
  - id: d2-114
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [superlative, speaker, number_words]
    holding: null
    context: []
    text: "the red 1 closest 2 me"
    expect: {understood: true, command: pick_up, object: g18}
  - id: d2-115
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [relation, perspective]
    holding: null
    context: []
    text: "From where I'm standing, take the red block just behind the surrounded blue one."
    expect: {understood: true, command: pick_up, object: g12}
  - id: d2-116
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [relation, perspective]
    holding: null
    context: []
    text: "The red block on my side of the blue one in the middle, please pick that up."
    expect: {understood: true, command: pick_up, object: g13}
  - id: d2-117
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [stacking]
    holding: null
    context: []
    text: "take the orange block off the book"
    expect: {understood: true, command: pick_up, object: g16}
  - id: d2-118
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [abstain, ambiguous]
    holding: null
    context: []
    text: "the orange one"
    expect: {ambiguous: true}
  - id: d2-119
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [relation, typo]
    holding: null
    context: []
    text: "red block nxt to the orange cup"
    expect: {understood: true, command: pick_up, object: g12}
  - id: d2-120
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [superlative, relation]
    holding: null
    context: []
    text: "Please pick up whichever yellow block is nearest the book."
    expect: {understood: true, command: pick_up, object: g07}
  - id: d2-121
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [between, group]
    holding: null
    context: []
    text: "Pick up the blue block between the cluster of greens and the orange cup."
    expect: {understood: true, command: pick_up, object: g14}
  - id: d2-122
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [negative, group, relative_clause]
    holding: null
    context: []
    text: "blue one thats not boxed in by the reds"
    expect: {understood: true, command: pick_up, object: g14}
  - id: d2-123
    scene: scenes/clutter_groups.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the third yellow block from my left."
    expect: {understood: true, command: pick_up, object: g07}
  - id: d2-124
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [region, perspective]
    holding: null
    context: []
    text: "Pick up the block in the back corner on my left."
    expect: {understood: true, command: pick_up, object: g08}
  - id: d2-125
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [picture_plane]
    holding: null
    context: []
    text: "top blue block"
    expect: {understood: true, command: pick_up, object: g14}
  - id: d2-126
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [pick_and_place, group]
    holding: null
    context: []
    text: "Put the lone green block in the orange cup."
    expect: {understood: true, object: g05, reference: g17, relation: in}
  - id: d2-127
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [placement, perspective, stacking]
    holding: g16
    context: []
    text: "set it down on the left side of the book, ur left"
    expect: {understood: true, command: place, object: g16, reference: g15, relation: left_of, perspective: robot}
  - id: d2-128
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [group, one_of, relative_clause]
    holding: null
    context: []
    text: "Pick up one of the two yellow blocks that are touching."
    expect: {understood: true, ambiguous: false, command: pick_up}
  - id: d2-129
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [conversation, placement]
    holding: g09
    context: ["grab the blue block surrounded by reds"]
    text: "now put it on the book"
    expect: {understood: true, command: place, object: g09, reference: g15, relation: 'on'}
  - id: d2-130
    scene: scenes/clutter_groups.yaml
    voice: careless
    tags: [conversation, correction, relation]
    holding: null
    context: ["pick up the red block near me"]
    text: "not that one, the red one next to the orange cup"
    expect: {understood: true, command: pick_up, object: g12}
  - id: d2-131
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [long, setup, group, pick_and_place, perspective, relative_clause]
    holding: null
    context: []
    text: "So on the right side of the table from where I'm standing there's a cluster of four green blocks, and a bit closer to me there are two yellow blocks right next to each other. I'd like you to take the yellow one of that pair that's further to my right and put it on the book."
    expect: {understood: true, object: g07, reference: g15, relation: 'on'}
  - id: d2-132
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "grab the pink block"
    expect: {understood: false}
  - id: d2-133
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [abstain, absent_object]
    holding: null
    context: []
    text: "Pick up the green cup."
    expect: {understood: false}
  - id: d2-134
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [abstain, ambiguous, group]
    holding: null
    context: []
    text: "Pick up the green block in the cluster."
    expect: {ambiguous: true}
  - id: d2-135
    scene: scenes/clutter_groups.yaml
    voice: chatty
    tags: [abstain, ambiguous, group, filler]
    holding: null
    context: []
    text: "oh, the yellow block by the other yellow one"
    expect: {ambiguous: true}
  - id: d2-136
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [speed]
    holding: g05
    context: []
    text: "go slow"
    expect: {understood: true, speed: slow}
  - id: d2-137
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [move, unattributed_perspective, number_words]
    holding: g14
    context: []
    text: "move it to the left ten cm"
    expect: {understood: true, command: move, object: g14, distance_m: 0.1}
  - id: d2-138
    scene: scenes/clutter_groups.yaml
    voice: terse
    tags: [release]
    holding: g16
    context: []
    text: "let go"
    expect: {understood: true, command: release}
  - id: d2-139
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [stacking]
    holding: null
    context: []
    text: "Pick up the blue block on the plate."
    expect: {understood: true, command: pick_up, object: k07}
  - id: d2-140
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [relation]
    holding: null
    context: []
    text: "red block by the cup"
    expect: {understood: true, command: pick_up, object: k03}
  - id: d2-141
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [superlative, relation]
    holding: null
    context: []
    text: "Pick up the blue block nearest the bowl."
    expect: {understood: true, command: pick_up, object: k08}
  - id: d2-142
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [superlative, speaker, relative_clause]
    holding: null
    context: []
    text: "Could you pick up the red block that's closest to me, please?"
    expect: {understood: true, command: pick_up, object: k04}
  - id: d2-143
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [setup, region, relative_clause]
    holding: null
    context: []
    text: "There are four red blocks. I want the one that's right in the middle of the table, not next to anything."
    expect: {understood: true, command: pick_up, object: k02}
  - id: d2-144
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [superlative, speaker, relative_clause]
    holding: null
    context: []
    text: "Pick up the green block that is farthest away from me."
    expect: {understood: true, command: pick_up, object: k09}
  - id: d2-145
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [between, speaker]
    holding: null
    context: []
    text: "Pick up the green block between me and the plate."
    expect: {understood: true, command: pick_up, object: k11}
  - id: d2-146
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [relation, perspective]
    holding: null
    context: []
    text: "the green block to the right of the plate, from my side"
    expect: {understood: true, command: pick_up, object: k10}
  - id: d2-147
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [superlative, perspective, group]
    holding: null
    context: []
    text: "Of the two green blocks on my left, take the one closer to me."
    expect: {understood: true, command: pick_up, object: k12}
  - id: d2-148
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the second blue block from your left."
    expect: {understood: true, command: pick_up, object: k05}
  - id: d2-149
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "2nd blue from my left"
    expect: {understood: true, command: pick_up, object: k06}
  - id: d2-150
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [pick_and_place, relation]
    holding: null
    context: []
    text: "Grab the red block next to the cup and put it in the bowl."
    expect: {understood: true, object: k03, reference: bowl, relation: in}
  - id: d2-151
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [placement]
    holding: k04
    context: []
    text: "put it on the plate beside the blue block"
    expect: {understood: true, command: place, object: k04, reference: plate, relation: 'on'}
  - id: d2-152
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [placement, between]
    holding: k02
    context: []
    text: "Put it between the cup and the bowl."
    expect: {understood: true, command: place, object: k02, relation: between}
  - id: d2-153
    scene: scenes/clutter_landmarks.yaml
    voice: precise
    tags: [placement, distance, perspective, number_words]
    holding: k11
    context: []
    text: "Place it five inches behind the bowl, behind as seen from me."
    expect: {understood: true, command: place, object: k11, reference: bowl, relation: behind, perspective: speaker, distance_m: 0.127}
  - id: d2-154
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [conversation, placement]
    holding: k08
    context: ["pick up the blue block near the bowl"]
    text: "put it in the cup"
    expect: {understood: true, command: place, object: k08, reference: cup, relation: in}
  - id: d2-155
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [conversation, correction, superlative]
    holding: null
    context: ["pick up the blue block on the plate"]
    text: "no, I meant the green one next to the plate, the one closest to me"
    expect: {understood: true, command: pick_up, object: k11}
  - id: d2-156
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "pick up the yellow block"
    expect: {understood: false}
  - id: d2-157
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [abstain, absent_object]
    holding: null
    context: []
    text: "Would you hand me the fork?"
    expect: {understood: false}
  - id: d2-158
    scene: scenes/clutter_landmarks.yaml
    voice: careless
    tags: [abstain, ambiguous, perspective]
    holding: null
    context: []
    text: "grab the green block on my left"
    expect: {ambiguous: true}
  - id: d2-159
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [picture_plane, superlative]
    holding: null
    context: []
    text: "Take the blue block nearest the bottom edge of the table."
    expect: {understood: true, command: pick_up, object: k08}
  - id: d2-160
    scene: scenes/clutter_landmarks.yaml
    voice: terse
    tags: [picture_plane, unattributed_perspective]
    holding: null
    context: []
    text: "top left block"
    expect: {understood: true, command: pick_up, object: k09}
  - id: d2-161
    scene: scenes/clutter_landmarks.yaml
    voice: polite
    tags: [question]
    holding: null
    context: []
    text: "can you get the cup for me?"
    expect: {understood: true, command: pick_up, object: cup}
  - id: d2-162
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [long, filler, pick_and_place, relation, relative_clause]
    holding: null
    context: []
    text: "Okay so, I'm setting the table and there's one thing out of place. On the plate there's a blue block that shouldn't be there. Could you, um, take it off the plate and drop it into the bowl, which is over on my left, nearer to me than the cup is? Thanks a lot."
    expect: {understood: true, object: k07, reference: bowl, relation: in}
  - id: d2-163
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [speed]
    holding: cup
    context: []
    text: "carry the cup really slowly, it's full"
    expect: {understood: true, speed: slow}
  - id: d2-164
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [orientation]
    holding: cup
    context: []
    text: "keep it upright"
    expect: {understood: true, command: keep, orientation: upright}
  - id: d2-165
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [move, distance, number_words]
    holding: k05
    context: []
    text: "Lift it up two inches."
    expect: {understood: true, command: move, object: k05, direction: up, distance_m: 0.0508}
  - id: d2-166
    scene: scenes/clutter_landmarks.yaml
    voice: plain
    tags: [negated, placement]
    holding: k06
    context: []
    text: "Don't put it in the bowl."
    expect: {understood: true, negated: true, avoid: [bowl]}
  - id: d2-167
    scene: scenes/clutter_landmarks.yaml
    voice: chatty
    tags: [stop]
    holding: null
    context: []
    text: "hold on, stop right there"
    expect: {understood: true, command: stop}
  - id: d2-168
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [size, superlative]
    holding: null
    context: []
    text: "smallest blue block"
    expect: {understood: true, command: pick_up, object: z01}
  - id: d2-169
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [size, superlative]
    holding: null
    context: []
    text: "Pick up the biggest blue block."
    expect: {understood: true, command: pick_up, object: z03}
  - id: d2-170
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [size]
    holding: null
    context: []
    text: "the lil red one"
    expect: {understood: true, command: pick_up, object: z04}
  - id: d2-171
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [size]
    holding: null
    context: []
    text: "Could you grab the large red block, please?"
    expect: {understood: true, command: pick_up, object: z05}
  - id: d2-172
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [stacking, size]
    holding: null
    context: []
    text: "Pick up the red block on the small box."
    expect: {understood: true, command: pick_up, object: z10}
  - id: d2-173
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [size]
    holding: null
    context: []
    text: "Pick up the tall box."
    expect: {understood: true, command: pick_up, object: z08}
  - id: d2-174
    scene: scenes/clutter_sizes.yaml
    voice: chatty
    tags: [setup, size, superlative, relative_clause]
    holding: null
    context: []
    text: "there are three brown boxes, get me the one that's the biggest"
    expect: {understood: true, command: pick_up, object: z07}
  - id: d2-175
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [size, superlative, robot, relative_clause]
    holding: null
    context: []
    text: "Of the blue blocks, pick up the medium-sized one that's closest to you."
    expect: {understood: true, command: pick_up, object: z02}
  - id: d2-176
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [pick_and_place, size, superlative, speaker]
    holding: null
    context: []
    text: "Put the small blue block on the plate near me."
    expect: {understood: true, object: z01, reference: z13, relation: 'on'}
  - id: d2-177
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [placement, perspective, size]
    holding: z02
    context: []
    text: "put it in front of the big box, in front from my side"
    expect: {understood: true, command: place, object: z02, reference: z07, relation: in_front_of, perspective: speaker}
  - id: d2-178
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [placement, size]
    holding: z04
    context: []
    text: "Put it on top of the big box."
    expect: {understood: true, command: place, object: z04, reference: z07, relation: 'on'}
  - id: d2-179
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [relation]
    holding: null
    context: []
    text: "Pick up the red block next to the plate."
    expect: {understood: true, command: pick_up, object: z05}
  - id: d2-180
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [relation, size]
    holding: null
    context: []
    text: "red block beside the tall box"
    expect: {understood: true, command: pick_up, object: z04}
  - id: d2-181
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [superlative, relation, size]
    holding: null
    context: []
    text: "Pick up the blue block closest to the big box."
    expect: {understood: true, command: pick_up, object: z11}
  - id: d2-182
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [ordinal, perspective, group]
    holding: null
    context: []
    text: "In the back row of blue blocks, take the second one from my right."
    expect: {understood: true, command: pick_up, object: z02}
  - id: d2-183
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [ordinal, perspective, group]
    holding: null
    context: []
    text: "3rd blue in the back row from ur right"
    expect: {understood: true, command: pick_up, object: z01}
  - id: d2-184
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [negative, group, relative_clause]
    holding: null
    context: []
    text: "the blue block that isn't in the back row"
    expect: {understood: true, command: pick_up, object: z11}
  - id: d2-185
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "the green box"
    expect: {understood: false}
  - id: d2-186
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [abstain, ordinal_past_end]
    holding: null
    context: []
    text: "Pick up the fourth brown box."
    expect: {understood: false}
  - id: d2-187
    scene: scenes/clutter_sizes.yaml
    voice: terse
    tags: [abstain, ambiguous]
    holding: null
    context: []
    text: "the white plate"
    expect: {ambiguous: true}
  - id: d2-188
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [abstain, ambiguous, size]
    holding: null
    context: []
    text: "Pick up the medium blue block."
    expect: {ambiguous: true}
  - id: d2-189
    scene: scenes/clutter_sizes.yaml
    voice: precise
    tags: [long, setup, size, negative, pick_and_place, perspective, relative_clause]
    holding: null
    context: []
    text: "On your left side of the table, near the tall box, there are a few things. I want the red one that's small, not the one on top of the little box. Pick it up and set it on the plate closest to me."
    expect: {understood: true, object: z04, reference: z13, relation: 'on'}
  - id: d2-190
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [question]
    holding: null
    context: []
    text: "could u hand me the book"
    expect: {understood: true, command: pick_up, object: z12}
  - id: d2-191
    scene: scenes/clutter_sizes.yaml
    voice: polite
    tags: [speed]
    holding: z03
    context: []
    text: "a bit faster please"
    expect: {understood: true, speed: fast}
  - id: d2-192
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [move, fraction, perspective]
    holding: z11
    context: []
    text: "Move it a quarter metre to my left."
    expect: {understood: true, command: move, object: z11, perspective: speaker, direction: right, distance_m: 0.25}
  - id: d2-193
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [conversation, placement]
    holding: z05
    context: ["pick up the biggest red block"]
    text: "put it on the book"
    expect: {understood: true, command: place, object: z05, reference: z12, relation: 'on'}
  - id: d2-194
    scene: scenes/clutter_sizes.yaml
    voice: careless
    tags: [conversation, correction, size]
    holding: null
    context: ["grab the small blue block"]
    text: "no, the big one"
    expect: {understood: true, command: pick_up, object: z03}
  - id: d2-195
    scene: scenes/clutter_sizes.yaml
    voice: plain
    tags: [release]
    holding: z10
    context: []
    text: "open your hand"
    expect: {understood: true, command: release}
  - id: d2-196
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "red cup"
    expect: {understood: true, command: pick_up, object: m01}
  - id: d2-197
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [category]
    holding: null
    context: []
    text: "Pick up the white can."
    expect: {understood: true, command: pick_up, object: m06}
  - id: d2-198
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [relation, typo]
    holding: null
    context: []
    text: "teh blue block next to the bowl"
    expect: {understood: true, command: pick_up, object: m10}
  - id: d2-199
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [superlative, speaker, relative_clause]
    holding: null
    context: []
    text: "Would you mind picking up the red block that's closest to me?"
    expect: {understood: true, command: pick_up, object: m11}
  - id: d2-200
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [setup, group, perspective]
    holding: null
    context: []
    text: "There's a row of three cups along your side of the table. Hand me the one in the middle."
    expect: {understood: true, command: pick_up, object: m02}
  - id: d2-201
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the third cup from my left."
    expect: {understood: true, command: pick_up, object: m01}
  - id: d2-202
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "the first can from your left"
    expect: {understood: true, command: pick_up, object: m04}
  - id: d2-203
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [superlative, relation]
    holding: null
    context: []
    text: "Pick up the can nearest the plate."
    expect: {understood: true, command: pick_up, object: m05}
  - id: d2-204
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [negative, relation, relative_clause]
    holding: null
    context: []
    text: "Pick up the blue block that's not next to the bowl."
    expect: {understood: true, command: pick_up, object: m13}
  - id: d2-205
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [negative, one_of]
    holding: null
    context: []
    text: "any can except the white one"
    expect: {understood: true, ambiguous: false, command: pick_up}
  - id: d2-206
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [region, perspective]
    holding: null
    context: []
    text: "Grab the white block over on my left, by the edge."
    expect: {understood: true, command: pick_up, object: m14}
  - id: d2-207
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [picture_plane, unattributed_perspective]
    holding: null
    context: []
    text: "bottom right red block"
    expect: {understood: true, command: pick_up, object: m11}
  - id: d2-208
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [relation]
    holding: null
    context: []
    text: "Pick up the white block next to the red can."
    expect: {understood: true, command: pick_up, object: m09}
  - id: d2-209
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [pick_and_place, relation]
    holding: null
    context: []
    text: "Pick up the white block near the red can and put it on the plate."
    expect: {understood: true, object: m09, reference: m12, relation: 'on'}
  - id: d2-210
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [placement]
    holding: m08
    context: []
    text: "put it in the red bowl"
    expect: {understood: true, command: place, object: m08, reference: m07, relation: in}
  - id: d2-211
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [placement, distance, perspective]
    holding: m13
    context: []
    text: "Put it 20 centimeters to the right of the blue cup, from my perspective."
    expect: {understood: true, command: place, object: m13, reference: m03, relation: right_of, perspective: speaker, distance_m: 0.2}
  - id: d2-212
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [placement, negated]
    holding: m14
    context: []
    text: "Put it on the plate, not in the bowl."
    expect: {understood: true, command: place, object: m14, reference: m12, relation: 'on', negated: true, avoid: [m07]}
  - id: d2-213
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [conversation, placement]
    holding: m03
    context: ["pick up the blue cup"]
    text: "now set it down next to the white cup"
    expect: {understood: true, command: place, object: m03, reference: m02, relation: next_to}
  - id: d2-214
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [conversation, correction]
    holding: null
    context: ["grab the red can"]
    text: "sorry, not the can, the red cup"
    expect: {understood: true, command: pick_up, object: m01}
  - id: d2-215
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "Pick up the green cup."
    expect: {understood: false}
  - id: d2-216
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [abstain, nonsense]
    holding: null
    context: []
    text: "blorp the cup into the zanzibar"
    expect: {understood: false}
  - id: d2-217
    scene: scenes/clutter_mixed.yaml
    voice: terse
    tags: [abstain, ambiguous]
    holding: null
    context: []
    text: "pick up the white one"
    expect: {ambiguous: true}
  - id: d2-218
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [abstain, ambiguous]
    holding: null
    context: []
    text: "Pick up the red block."
    expect: {ambiguous: true}
  - id: d2-219
    scene: scenes/clutter_mixed.yaml
    voice: polite
    tags: [question]
    holding: null
    context: []
    text: "can you pick up the white cup for me?"
    expect: {understood: true, command: pick_up, object: m02}
  - id: d2-220
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [speed]
    holding: m02
    context: []
    text: "careful, go slowly near the red bowl"
    expect: {understood: true, speed: slow}
  - id: d2-221
    scene: scenes/clutter_mixed.yaml
    voice: plain
    tags: [orientation]
    holding: m01
    context: []
    text: "keep the red cup upright"
    expect: {understood: true, command: keep, object: m01, orientation: upright}
  - id: d2-222
    scene: scenes/clutter_mixed.yaml
    voice: careless
    tags: [move, distance]
    holding: m05
    context: []
    text: "bring it 5 cm towards me"
    expect: {understood: true, command: move, object: m05, direction: forward, distance_m: 0.05}
  - id: d2-223
    scene: scenes/clutter_mixed.yaml
    voice: chatty
    tags: [long, pick_and_place, perspective]
    holding: null
    context: []
    text: "Hey, so, I'm cleaning up after lunch and I need a hand. Could you grab the blue cup, the one on your right-hand side nearest to you, and put it in the red bowl? Don't worry about the cans."
    expect: {understood: true, object: m03, reference: m07, relation: in}
  - id: d2-224
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [pick_and_place]
    holding: null
    context: []
    text: "Put the green block on the plate."
    expect: {understood: true, object: green_block, reference: plate, relation: 'on'}
  - id: d2-225
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [filler, polite, pick_and_place]
    holding: null
    context: []
    text: "okay um, could you put the mug in the bowl? thanks"
    expect: {understood: true, object: mug, reference: bowl, relation: in}
  - id: d2-226
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [speed, relation]
    holding: bottle
    context: []
    text: "Please move slowly when you're near the person."
    expect: {understood: true, speed: slow}
  - id: d2-227
    scene: scenes/simple_kitchen.yaml
    voice: careless
    tags: [orientation, typo]
    holding: mug
    context: []
    text: "keep it uprite"
    expect: {understood: true, command: keep, orientation: upright}
  - id: d2-228
    scene: scenes/simple_kitchen.yaml
    voice: precise
    tags: [placement, distance, perspective, number_words]
    holding: green_block
    context: []
    text: "Place it twelve centimetres to the left of the plate, from my point of view."
    expect: {understood: true, command: place, object: green_block, reference: plate, relation: left_of, perspective: speaker, distance_m: 0.12}
  - id: d2-229
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [placement, negated]
    holding: green_block
    context: []
    text: "Don't put it in the bowl, put it on the plate."
    expect: {understood: true, command: place, object: green_block, reference: plate, relation: 'on', negated: true, avoid: [bowl]}
  - id: d2-230
    scene: scenes/simple_kitchen.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "bottle"
    expect: {understood: true, command: pick_up, object: bottle}
  - id: d2-231
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [question]
    holding: null
    context: []
    text: "Can I have the red mug?"
    expect: {understood: true, command: pick_up, object: mug}
  - id: d2-232
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [setup]
    holding: null
    context: []
    text: "So there's only one block on the table, the green one. Can you grab it?"
    expect: {understood: true, command: pick_up, object: green_block}
  - id: d2-233
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [move, relation]
    holding: bowl
    context: []
    text: "move the bowl away from the person"
    expect: {understood: true, command: move, object: bowl, reference: person, relation: away_from}
  - id: d2-234
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "pick up the purple mug"
    expect: {understood: false}
  - id: d2-235
    scene: scenes/simple_kitchen.yaml
    voice: terse
    tags: [abstain, ambiguous]
    holding: null
    context: []
    text: "the green one"
    expect: {ambiguous: true}
  - id: d2-236
    scene: scenes/simple_kitchen.yaml
    voice: chatty
    tags: [long, pick_and_place, speed, perspective, relative_clause]
    holding: null
    context: []
    text: "I'm going to need the counter cleared a bit before I start cooking. First thing, could you take the red mug that's over on your left and put it into the blue bowl? And please go slowly and carefully, because I'm standing right here next to the table."
    expect: {understood: true, object: mug, reference: bowl, relation: in, speed: slow}
  - id: d2-237
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [conversation, placement]
    holding: green_block
    context: ["pick up the green block"]
    text: "actually, put it back down"
    expect: {understood: true, command: place, object: green_block}
  - id: d2-238
    scene: scenes/simple_kitchen.yaml
    voice: terse
    tags: [stop]
    holding: null
    context: []
    text: "STOP"
    expect: {understood: true, command: stop}
  - id: d2-239
    scene: scenes/simple_kitchen.yaml
    voice: polite
    tags: [release]
    holding: mug
    context: []
    text: "you can let go of the mug now"
    expect: {understood: true, command: release}
  - id: d2-240
    scene: scenes/simple_kitchen.yaml
    voice: careless
    tags: [speed]
    holding: plate
    context: []
    text: "speed it up"
    expect: {understood: true, speed: fast}
  - id: d2-241
    scene: scenes/simple_kitchen.yaml
    voice: plain
    tags: [move, relation]
    holding: bottle
    context: []
    text: "Bring the bottle over towards the person."
    expect: {understood: true, command: move, object: bottle, reference: person, relation: toward}
  - id: d2-242
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [pick_and_place]
    holding: null
    context: []
    text: "Put the red block on the book."
    expect: {understood: true, object: red_block, reference: book, relation: 'on'}
  - id: d2-243
    scene: scenes/simple_desk.yaml
    voice: precise
    tags: [placement, negated]
    holding: red_block
    context: []
    text: "Put it down next to the cup, but don't put it on the laptop."
    expect: {understood: true, command: place, object: red_block, reference: cup, relation: next_to, negated: true, avoid: [laptop]}
  - id: d2-244
    scene: scenes/simple_desk.yaml
    voice: careless
    tags: [negated, typo]
    holding: cup
    context: []
    text: "dont put the cup on the laptop"
    expect: {understood: true, negated: true, avoid: [laptop]}
  - id: d2-245
    scene: scenes/simple_desk.yaml
    voice: polite
    tags: [move, relation]
    holding: can
    context: []
    text: "Would you mind moving the can a little further from the laptop?"
    expect: {understood: true, command: move, object: can, reference: laptop, relation: away_from}
  - id: d2-246
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [placement, perspective]
    holding: can
    context: []
    text: "Put it to the right of the laptop, your right."
    expect: {understood: true, command: place, object: can, reference: laptop, relation: right_of, perspective: robot}
  - id: d2-247
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [filler]
    holding: null
    context: []
    text: "hmm, the cup, could you grab the cup"
    expect: {understood: true, command: pick_up, object: cup}
  - id: d2-248
    scene: scenes/simple_desk.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "book"
    expect: {understood: true, command: pick_up, object: book}
  - id: d2-249
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [abstain, absent_object]
    holding: null
    context: []
    text: "Pick up the stapler."
    expect: {understood: false}
  - id: d2-250
    scene: scenes/simple_desk.yaml
    voice: polite
    tags: [question, pick_and_place]
    holding: null
    context: []
    text: "could you put the can on the book?"
    expect: {understood: true, object: can, reference: book, relation: 'on'}
  - id: d2-251
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [speed, relation]
    holding: cup
    context: []
    text: "go slower near the laptop"
    expect: {understood: true, speed: slow}
  - id: d2-252
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [orientation]
    holding: cup
    context: []
    text: "Hold it sideways."
    expect: {understood: true, orientation: sideways}
  - id: d2-253
    scene: scenes/simple_desk.yaml
    voice: careless
    tags: [placement, distance, perspective, number_words]
    holding: red_block
    context: []
    text: "put it 10 inches right of the book from my side"
    expect: {understood: true, command: place, object: red_block, reference: book, relation: right_of, perspective: speaker, distance_m: 0.254}
  - id: d2-254
    scene: scenes/simple_desk.yaml
    voice: plain
    tags: [conversation, placement]
    holding: red_block
    context: ["pick up the red block"]
    text: "put it in the cup"
    expect: {understood: true, command: place, object: red_block, reference: cup, relation: in}
  - id: d2-255
    scene: scenes/simple_desk.yaml
    voice: chatty
    tags: [conversation, correction, placement]
    holding: red_block
    context: ["put the red block on the book"]
    text: "no wait, on the laptop"
    expect: {understood: true, command: place, object: red_block, reference: laptop, relation: 'on'}
  - id: d2-256
    scene: scenes/simple_desk.yaml
    voice: precise
    tags: [long, pick_and_place, speed, negated, perspective, relative_clause]
    holding: null
    context: []
    text: "I'd like you to pick up the green can, which is on your left at the edge of the table, and put it on the book, moving slowly as you pass the laptop, and please don't put it down on the laptop itself."
    expect: {understood: true, object: can, reference: book, relation: 'on', negated: true, avoid: [laptop], speed: slow}
  - id: d2-257
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [pick_and_place]
    holding: null
    context: []
    text: "Put the red cup on the plate."
    expect: {understood: true, object: red_cup, reference: plate, relation: 'on'}
  - id: d2-258
    scene: scenes/simple_cups.yaml
    voice: careless
    tags: [typo, pick_and_place]
    holding: null
    context: []
    text: "put teh white cup on the yelow plate"
    expect: {understood: true, object: white_cup, reference: plate, relation: 'on'}
  - id: d2-259
    scene: scenes/simple_cups.yaml
    voice: precise
    tags: [perspective]
    holding: null
    context: []
    text: "Pick up the cup on my right."
    expect: {understood: true, command: pick_up, object: red_cup}
  - id: d2-260
    scene: scenes/simple_cups.yaml
    voice: polite
    tags: [superlative, relation, relative_clause]
    holding: null
    context: []
    text: "could you please pick up the cup that's closer to the plate?"
    expect: {understood: true, command: pick_up, object: white_cup}
  - id: d2-261
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [abstain, ambiguous]
    holding: null
    context: []
    text: "pick up the cup"
    expect: {ambiguous: true}
  - id: d2-262
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [placement, between]
    holding: can
    context: []
    text: "set the can down between the two cups"
    expect: {understood: true, command: place, object: can, relation: between}
  - id: d2-263
    scene: scenes/simple_cups.yaml
    voice: precise
    tags: [move, distance, perspective, number_words]
    holding: red_cup
    context: []
    text: "Move it one foot to your left."
    expect: {understood: true, command: move, object: red_cup, perspective: robot, direction: left, distance_m: 0.3048}
  - id: d2-264
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "Pick up the green cup."
    expect: {understood: false}
  - id: d2-265
    scene: scenes/simple_cups.yaml
    voice: chatty
    tags: [conversation, correction]
    holding: null
    context: ["grab the white cup"]
    text: "oops, no, the red one"
    expect: {understood: true, command: pick_up, object: red_cup}
  - id: d2-266
    scene: scenes/simple_cups.yaml
    voice: plain
    tags: [superlative, speaker]
    holding: null
    context: []
    text: "Pick up the cup farthest from me."
    expect: {understood: true, command: pick_up, object: white_cup}
  - id: d2-267
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [pick_and_place]
    holding: null
    context: []
    text: "Put the yellow block on the book."
    expect: {understood: true, object: yellow_block, reference: book, relation: 'on'}
  - id: d2-268
    scene: scenes/simple_books.yaml
    voice: terse
    tags: [pick_and_place]
    holding: null
    context: []
    text: "orange block on the laptop"
    expect: {understood: true, object: orange_block, reference: laptop, relation: 'on'}
  - id: d2-269
    scene: scenes/simple_books.yaml
    voice: precise
    tags: [placement, perspective]
    holding: mug
    context: []
    text: "Put the mug down to the left of the book, my left."
    expect: {understood: true, command: place, object: mug, reference: book, relation: left_of, perspective: speaker}
  - id: d2-270
    scene: scenes/simple_books.yaml
    voice: chatty
    tags: [question, perspective]
    holding: null
    context: []
    text: "which block is on my left? pick that one up"
    expect: {understood: true, command: pick_up, object: yellow_block}
  - id: d2-271
    scene: scenes/simple_books.yaml
    voice: careless
    tags: [relation]
    holding: null
    context: []
    text: "the block near the laptop"
    expect: {understood: true, command: pick_up, object: orange_block}
  - id: d2-272
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "Grab the blue block."
    expect: {understood: false}
  - id: d2-273
    scene: scenes/simple_books.yaml
    voice: polite
    tags: [question, pick_and_place]
    holding: null
    context: []
    text: "Could you put the orange block on the red book?"
    expect: {understood: true, object: orange_block, reference: book, relation: 'on'}
  - id: d2-274
    scene: scenes/simple_books.yaml
    voice: plain
    tags: [placement, speed]
    holding: yellow_block
    context: []
    text: "put it on the book, slowly"
    expect: {understood: true, command: place, object: yellow_block, reference: book, relation: 'on', speed: slow}
  - id: d2-275
    scene: scenes/simple_books.yaml
    voice: chatty
    tags: [negated, filler]
    holding: mug
    context: []
    text: "yeah just, like, don't put it on the laptop"
    expect: {understood: true, negated: true, avoid: [laptop]}
  - id: d2-276
    scene: scenes/simple_books.yaml
    voice: precise
    tags: [long, setup, pick_and_place, perspective, relative_clause]
    holding: null
    context: []
    text: "There are two blocks on the table, a yellow one and an orange one, at opposite ends on your side. Please take the one that's on your right-hand side and put it on top of the red book, which is the one on my left."
    expect: {understood: true, object: yellow_block, reference: book, relation: 'on'}
  - id: d2-277
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [pick_and_place, superlative, robot]
    holding: null
    context: []
    text: "Put the blue block nearest you in the box."
    expect: {understood: true, object: block_a, reference: box, relation: in}
  - id: d2-278
    scene: scenes/simple_box.yaml
    voice: precise
    tags: [superlative, speaker, relative_clause]
    holding: null
    context: []
    text: "Pick up the blue block that's closer to me."
    expect: {understood: true, command: pick_up, object: block_b}
  - id: d2-279
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [abstain, ambiguous]
    holding: null
    context: []
    text: "Pick up the blue block."
    expect: {ambiguous: true}
  - id: d2-280
    scene: scenes/simple_box.yaml
    voice: polite
    tags: [superlative, relation, relative_clause]
    holding: null
    context: []
    text: "Could you hand me the blue block that's closest to the bottle?"
    expect: {understood: true, command: pick_up, object: block_a}
  - id: d2-281
    scene: scenes/simple_box.yaml
    voice: careless
    tags: [placement]
    holding: block_b
    context: []
    text: "drop it in the bowl"
    expect: {understood: true, command: place, object: block_b, reference: bowl, relation: in}
  - id: d2-282
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [pick_and_place]
    holding: null
    context: []
    text: "put the bottle in the box"
    expect: {understood: true, object: bottle, reference: box, relation: in}
  - id: d2-283
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [placement]
    holding: block_a
    context: []
    text: "Put it on top of the box."
    expect: {understood: true, command: place, object: block_a, reference: box, relation: 'on'}
  - id: d2-284
    scene: scenes/simple_box.yaml
    voice: terse
    tags: [abstain, absent_colour]
    holding: null
    context: []
    text: "red block"
    expect: {understood: false}
  - id: d2-285
    scene: scenes/simple_box.yaml
    voice: chatty
    tags: [one_of]
    holding: null
    context: []
    text: "either blue block is fine, just grab one"
    expect: {understood: true, ambiguous: false, command: pick_up}
  - id: d2-286
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [move, distance, number_words]
    holding: bottle
    context: []
    text: "Raise it by three centimetres."
    expect: {understood: true, command: move, object: bottle, direction: up, distance_m: 0.03}
  - id: d2-287
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [ordinal, perspective, group]
    holding: null
    context: []
    text: "In the row closest to me, pick up the second block from my left."
    expect: {understood: true, command: pick_up, object: b14}
  - id: d2-288
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [ordinal, perspective, group]
    holding: null
    context: []
    text: "4th block from ur left in the back row"
    expect: {understood: true, command: pick_up, object: b04}
  - id: d2-289
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [ordinal, perspective, group, number_words]
    holding: null
    context: []
    text: "the fifth block from my right in the middle row"
    expect: {understood: true, command: pick_up, object: b10}
  - id: d2-290
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [abstain, ordinal_past_end, group]
    holding: null
    context: []
    text: "Pick up the sixth block in the front row, counting from my left."
    expect: {understood: false}
  - id: d2-291
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [superlative, ordinal, speaker, relative_clause]
    holding: null
    context: []
    text: "Pick up the blue block that's second closest to me."
    expect: {understood: true, command: pick_up, object: b11}
  - id: d2-292
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [superlative]
    holding: null
    context: []
    text: "frontmost yellow block"
    expect: {understood: true, command: pick_up, object: b14}
  - id: d2-293
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [superlative]
    holding: null
    context: []
    text: "the green block furthest back"
    expect: {understood: true, command: pick_up, object: b02}
  - id: d2-294
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [group]
    holding: null
    context: []
    text: "Pick up the middle block of the back row."
    expect: {understood: true, command: pick_up, object: b03}
  - id: d2-295
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [region, perspective]
    holding: null
    context: []
    text: "the block in the corner near you, on my right, that one"
    expect: {understood: true, command: pick_up, object: b01}
  - id: d2-296
    scene: scenes/clutter_blocks_a.yaml
    voice: terse
    tags: [picture_plane, unattributed_perspective]
    holding: null
    context: []
    text: "bottom left block"
    expect: {understood: true, command: pick_up, object: b15}
  - id: d2-297
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [relation, relative_clause]
    holding: null
    context: []
    text: "Pick up the yellow block that's touching a green one."
    expect: {understood: true, command: pick_up, object: b07}
  - id: d2-298
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [between, relative_clause, group]
    holding: null
    context: []
    text: "Pick up the green block that sits between the red one and the blue one in the back row."
    expect: {understood: true, command: pick_up, object: b02}
  - id: d2-299
    scene: scenes/clutter_blocks_a.yaml
    voice: polite
    tags: [negative, group, relative_clause]
    holding: null
    context: []
    text: "Could you take the red block that's neither in the back row nor in the row next to me?"
    expect: {understood: true, command: pick_up, object: b08}
  - id: d2-300
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [conversation, correction, relation]
    holding: null
    context: ["pick up the yellow block in the middle row"]
    text: "no, the one next to it"
    expect: {understood: true, command: pick_up, object: b06}
  - id: d2-301
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [release]
    holding: b13
    context: []
    text: "drop it there"
    expect: {understood: true, command: release}
  - id: d2-302
    scene: scenes/clutter_blocks_a.yaml
    voice: chatty
    tags: [long, setup, ordinal, perspective, group]
    holding: null
    context: []
    text: "Okay, so this is a bit of a puzzle for you. There are three rows of blocks, and I want you to look at the row in the middle, not the one right next to you and not the one near me. In that middle row, count from my right-hand side and go to the third block along. That one, the red one I think, is the one I'd like you to pick up."
    expect: {understood: true, command: pick_up, object: b08}
  - id: d2-303
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [superlative, ordinal, robot, relative_clause]
    holding: null
    context: []
    text: "Pick up the yellow block that's second closest to you."
    expect: {understood: true, command: pick_up, object: b07}
  - id: d2-304
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [ordinal, perspective, number_words]
    holding: null
    context: []
    text: "pick up the fourth blue block from my left"
    expect: {understood: true, command: pick_up, object: b11}
  - id: d2-305
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [abstain, ambiguous, group]
    holding: null
    context: []
    text: "Pick up the red block in the back row."
    expect: {ambiguous: true}
  - id: d2-306
    scene: scenes/clutter_blocks_a.yaml
    voice: precise
    tags: [placement, distance, perspective, fraction]
    holding: b12
    context: []
    text: "Put it 1.5 inches behind the yellow block in the front row, behind from my side."
    expect: {understood: true, command: place, object: b12, reference: b14, relation: behind, perspective: speaker, distance_m: 0.0381}
  - id: d2-307
    scene: scenes/clutter_blocks_a.yaml
    voice: careless
    tags: [abstain, signed_distance]
    holding: b03
    context: []
    text: "move it -5 cm"
    expect: {understood: false}
  - id: d2-308
    scene: scenes/clutter_blocks_a.yaml
    voice: plain
    tags: [move, distance, perspective, decimal]
    holding: b08
    context: []
    text: "move it 0.15 m to your right"
    expect: {understood: true, command: move, object: b08, perspective: robot, direction: right, distance_m: 0.15}
  - id: d2-309
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [region]
    holding: null
    context: []
    text: "Pick up the red block at the back."
    expect: {understood: true, command: pick_up, object: q13}
  - id: d2-310
    scene: scenes/fresh_ring.yaml
    voice: careless
    tags: [move, fraction, perspective]
    holding: q11
    context: []
    text: "move it half a metre to my left"
    expect: {understood: true, command: move, object: q11, perspective: speaker, direction: right, distance_m: 0.5}
  - id: d2-311
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [stacking, relation, perspective]
    holding: null
    context: []
    text: "Pick up the block under the red one on my left."
    expect: {understood: true, command: pick_up, object: s06}
  - id: d2-312
    scene: scenes/fresh_stacks.yaml
    voice: terse
    tags: [superlative]
    holding: null
    context: []
    text: "frontmost red block"
    expect: {understood: true, command: pick_up, object: s10}
  - id: d2-313
    scene: scenes/fresh_clusters.yaml
    voice: chatty
    tags: [conversation, correction, relation, perspective]
    holding: null
    context: ["pick up the orange block in the row of three"]
    text: "no, the one next to it on my right"
    expect: {understood: true, command: pick_up, object: c07}
  - id: d2-314
    scene: scenes/fresh_clusters.yaml
    voice: careless
    tags: [release]
    holding: c12
    context: []
    text: "right there, let it go"
    expect: {understood: true, command: release}
  - id: d2-315
    scene: scenes/clutter_groups.yaml
    voice: plain
    tags: [negative, relation, relative_clause]
    holding: null
    context: []
    text: "Pick up the blue block that's farther from the red ones."
    expect: {understood: true, command: pick_up, object: g14}
  - id: d2-316
    scene: scenes/clutter_groups.yaml
    voice: polite
    tags: [group]
    holding: null
    context: []
    text: "Could you grab the only orange block, please?"
    expect: {understood: true, command: pick_up, object: g16}
  - id: d2-317
    scene: scenes/simple_box.yaml
    voice: plain
    tags: [superlative, relation, relative_clause]
    holding: null
    context: []
    text: "Pick up the blue block that's farther from the bowl."
    expect: {understood: true, command: pick_up, object: block_b}
  - id: d2-318
    scene: scenes/fresh_ring.yaml
    voice: polite
    tags: [polite_wrapper, superlative, robot]
    holding: null
    context: []
    text: "When you get a chance, bring me the green block closest to you."
    expect: {understood: true, command: pick_up, object: q06}
  - id: d2-319
    scene: scenes/fresh_ring.yaml
    voice: plain
    tags: [perspective, robot_named]
    holding: null
    context: []
    text: "Pick up the blue block on the robot's right."
    expect: {understood: true, command: pick_up, object: q07}
  - id: d2-320
    scene: scenes/fresh_ring.yaml
    voice: careless
    tags: [contraction, relation, perspective]
    holding: null
    context: []
    text: "lets grab the red one on ur right side of the bowl"
    expect: {understood: true, command: pick_up, object: q08}
  - id: d2-321
    scene: scenes/fresh_ring.yaml
    voice: chatty
    tags: [polite_wrapper, between, relative_clause]
    holding: null
    context: []
    text: "I need you to take the blue block that's between the red one on my left and the green one at the back."
    expect: {understood: true, command: pick_up, object: q07}
  - id: d2-322
    scene: scenes/fresh_ring.yaml
    voice: precise
    tags: [pick_and_place, superlative, distance, perspective, number_words]
    holding: null
    context: []
    text: "Take the green block nearest me and put it five centimetres in front of the cup, in front from my side."
    expect: {understood: true, object: q09, reference: q12, relation: in_front_of, perspective: speaker, distance_m: 0.05}
  - id: d2-323
    scene: scenes/fresh_stacks.yaml
    voice: careless
    tags: [question, contraction, stacking, perspective]
    holding: null
    context: []
    text: "whats on top of the short stack on my left? grab that"
    expect: {understood: true, command: pick_up, object: s07}
  - id: d2-324
    scene: scenes/fresh_stacks.yaml
    voice: polite
    tags: [pick_and_place, stacking, robot_named]
    holding: null
    context: []
    text: "Would you mind taking the red block off the short stack on the robot's left and putting it on the plate?"
    expect: {understood: true, object: s02, reference: s11, relation: 'on'}
  - id: d2-325
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [stacking, superlative, relation]
    holding: null
    context: []
    text: "bring me the bottom block of the stack closest to the box"
    expect: {understood: true, command: pick_up, object: s03}
  - id: d2-326
    scene: scenes/fresh_stacks.yaml
    voice: plain
    tags: [conversation, correction, stacking]
    holding: null
    context: ["pick up the top block of the tall stack"]
    text: "no, the one under it"
    expect: {understood: true, command: pick_up, object: s04}
  - id: d2-327
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [group, superlative, relation, relative_clause]
    holding: null
    context: []
    text: "Bring me the blue block in the square that's nearest the can."
    expect: {understood: true, command: pick_up, object: c03}
  - id: d2-328
    scene: scenes/fresh_clusters.yaml
    voice: plain
    tags: [placement]
    holding: c09
    context: []
    text: "put it on the book next to the orange block"
    expect: {understood: true, command: place, object: c09, reference: c11, relation: 'on'}
  - id: d2-329
    scene: scenes/fresh_clusters.yaml
    voice: polite
    tags: [polite_wrapper, pick_and_place]
    holding: null
    context: []
    text: "when you get a chance, put the mug next to the can"
    expect: {understood: true, object: c10, reference: c13, relation: next_to}
  - id: d2-330
    scene: scenes/clutter_mixed.yaml
    voice: precise
    tags: [superlative, robot_named]
    holding: null
    context: []
    text: "Bring me the leftmost cup, left from the robot's side."
    expect: {understood: true, command: pick_up, object: m01}
  - id: d2-331
    scene: scenes/simple_desk.yaml
    voice: careless
    tags: [contraction, pick_and_place]
    holding: null
    context: []
    text: "lets put the cup on the book"
    expect: {understood: true, object: cup, reference: book, relation: 'on'}
