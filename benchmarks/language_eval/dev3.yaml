# placeholder header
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
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [group, region]
    holding: null
    context: []
    text: "Pick up the block in the middle of the diagonal line."
    expect: {understood: true, command: pick_up, object: d04}
  - id: d3-042
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [group, negation, colour]
    holding: null
    context: []
    text: "blue block not on the line"
    expect: {understood: true, command: pick_up, object: d10}
  - id: d3-043
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [relation, next_to, colour]
    holding: null
    context: []
    text: "Pick up the blue block next to the white cup."
    expect: {understood: true, command: pick_up, object: d10}
  - id: d3-044
    scene: scenes/fresh3_diagonal.yaml
    voice: chatty
    tags: [between, colour, group]
    holding: null
    context: []
    text: "So along that slanted line there's one green block with a blue block on each side of it. That's the one I want, could you pick it up?"
    expect: {understood: true, command: pick_up, object: d06}
  - id: d3-045
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Pick up the second green block from my left."
    expect: {understood: true, command: pick_up, object: d03}
  - id: d3-046
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Pick up the third green block counting from your left."
    expect: {understood: true, command: pick_up, object: d03}
  - id: d3-047
    scene: scenes/fresh3_diagonal.yaml
    voice: careless
    tags: [ordinal, perspective, colour, typo]
    holding: null
    context: []
    text: "gimme the 4th green from ur left"
    expect: {understood: true, command: pick_up, object: d01}
  - id: d3-048
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Take the second blue block from your left."
    expect: {understood: true, command: pick_up, object: d05}
  - id: d3-049
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [ordinal, perspective, colour]
    holding: null
    context: []
    text: "Take the third blue block from my left."
    expect: {understood: true, command: pick_up, object: d05}
  - id: d3-050
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [ordinal, perspective, colour, abstain]
    holding: null
    context: []
    text: "fifth blue block from my right"
    expect: {understood: false}
  - id: d3-051
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [ordinal, perspective]
    holding: null
    context: []
    text: "Pick up the fourth block from my right."
    expect: {understood: true, command: pick_up, object: d04}
  - id: d3-052
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [ordinal, perspective, group]
    holding: null
    context: []
    text: "Counting along the diagonal from the end nearest me, pick up the third block."
    expect: {understood: true, command: pick_up, object: d03}
  - id: d3-053
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [ordinal, perspective, group, map_words]
    holding: null
    context: []
    text: "Start at the top end of the line, the end furthest from me, and take the second block in from there."
    expect: {understood: true, command: pick_up, object: d06}
  - id: d3-054
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the green block closest to you."
    expect: {understood: true, command: pick_up, object: d06}
  - id: d3-055
    scene: scenes/fresh3_diagonal.yaml
    voice: polite
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Could you get me the blue block that's farthest from you?"
    expect: {understood: true, command: pick_up, object: d02}
  - id: d3-056
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [superlative, perspective]
    holding: null
    context: []
    text: "Pick up the block closest to you."
    expect: {understood: true, command: pick_up, object: d10}
  - id: d3-057
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [superlative, perspective, category]
    holding: null
    context: []
    text: "cup nearest me"
    expect: {understood: true, command: pick_up, object: d09}
  - id: d3-058
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [colour, category]
    holding: null
    context: []
    text: "Pick up the red cup."
    expect: {understood: true, command: pick_up, object: d09}
  - id: d3-059
    scene: scenes/fresh3_diagonal.yaml
    voice: careless
    tags: [colour, category, typo]
    holding: null
    context: []
    text: "pick up teh grey bowl"
    expect: {understood: true, command: pick_up, object: d11}
  - id: d3-060
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [region, perspective, group]
    holding: null
    context: []
    text: "Pick up the block at the end of the line in the corner on my left."
    expect: {understood: true, command: pick_up, object: d01}
  - id: d3-061
    scene: scenes/fresh3_diagonal.yaml
    voice: chatty
    tags: [group, pair, perspective]
    holding: null
    context: []
    text: "Two of the green blocks are right next to each other in the line. Of those two, the one that's nearer to me, please."
    expect: {understood: true, command: pick_up, object: d03}
  - id: d3-062
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [pair, group, perspective]
    holding: null
    context: []
    text: "Of the two green blocks next to each other, take the one closer to you."
    expect: {understood: true, command: pick_up, object: d04}
  - id: d3-063
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [relation, category, colour]
    holding: null
    context: []
    text: "Pick up the white cup."
    expect: {understood: true, command: pick_up, object: d08}
  - id: d3-064
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [colour, category, ambiguous]
    holding: null
    context: []
    text: "Pick up the cup."
    expect: {ambiguous: true}
  - id: d3-065
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [colour, abstain]
    holding: null
    context: []
    text: "yellow block"
    expect: {understood: false}
  - id: d3-066
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [category, abstain]
    holding: null
    context: []
    text: "Pick up the plate."
    expect: {understood: false}
  - id: d3-067
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [placement, in]
    holding: d05
    context: []
    text: "Put it in the bowl."
    expect: {understood: true, command: place, object: d05, reference: d11, relation: in}
  - id: d3-068
    scene: scenes/fresh3_diagonal.yaml
    voice: polite
    tags: [placement, next_to]
    holding: d04
    context: []
    text: "Would you set it down beside the red cup, please?"
    expect: {understood: true, command: place, object: d04, reference: d09, relation: next_to}
  - id: d3-069
    scene: scenes/fresh3_diagonal.yaml
    voice: precise
    tags: [placement, relation, perspective, distance]
    holding: d02
    context: []
    text: "Place it 15 centimetres in front of the white cup, in front from my side."
    expect: {understood: true, command: place, object: d02, reference: d08, relation: in_front_of, perspective: speaker, distance_m: 0.15}
  - id: d3-070
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [placement, relation, perspective]
    holding: d07
    context: []
    text: "Put it behind the bowl, from your point of view."
    expect: {understood: true, command: place, object: d07, reference: d11, relation: behind, perspective: robot}
  - id: d3-071
    scene: scenes/fresh3_diagonal.yaml
    voice: careless
    tags: [move, distance, perspective]
    holding: d06
    context: []
    text: "move it 2 inches to ur right"
    expect: {understood: true, command: move, object: d06, direction: right, distance_m: 0.0508}
  - id: d3-072
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [move]
    holding: d03
    context: []
    text: "Lift it up a little."
    expect: {understood: true, command: move, object: d03, direction: up}
  - id: d3-073
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [negation, placement, in]
    holding: d01
    context: []
    text: "Don't put it in the bowl."
    expect: {understood: true, negated: true, avoid: [d11]}
  - id: d3-074
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["Pick up the blue block next to the white cup."]
    text: "No, sorry, the blue one at the far end of the line, away from me."
    expect: {understood: true, command: pick_up, object: d07}
  - id: d3-075
    scene: scenes/fresh3_diagonal.yaml
    voice: plain
    tags: [conversation, correction, ordinal]
    holding: null
    context: ["Pick up the second green block from my left."]
    text: "No, the other one, the third."
    expect: {understood: true, command: pick_up, object: d04}
  - id: d3-076
    scene: scenes/fresh3_diagonal.yaml
    voice: chatty
    tags: [pick_and_place, in, superlative]
    holding: null
    context: []
    text: "Okay, last thing, grab the green block that's nearest to me and pop it in the bowl, thanks."
    expect: {object: d01, reference: d11, relation: in}
  - id: d3-077
    scene: scenes/fresh3_diagonal.yaml
    voice: polite
    tags: [pick_and_place, next_to, group]
    holding: null
    context: []
    text: "Please take the blue block at the far end of the line, the end nearest you, and place it next to the white cup."
    expect: {object: d07, reference: d08, relation: next_to}
  - id: d3-078
    scene: scenes/fresh3_diagonal.yaml
    voice: terse
    tags: [release]
    holding: d05
    context: []
    text: "drop it"
    expect: {understood: true, command: release}
  - id: d3-079
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, 'on', colour]
    holding: null
    context: []
    text: "Pick up the red block on top of the box."
    expect: {understood: true, command: pick_up, object: b05}
  - id: d3-080
    scene: scenes/fresh3_around_box.yaml
    voice: terse
    tags: [relation, 'on']
    holding: null
    context: []
    text: "block on the box"
    expect: {understood: true, command: pick_up, object: b05}
  - id: d3-081
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, in_front_of, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block in front of the box, on my side."
    expect: {understood: true, command: pick_up, object: b01}
  - id: d3-082
    scene: scenes/fresh3_around_box.yaml
    voice: precise
    tags: [between, colour, perspective]
    holding: null
    context: []
    text: "Take the green block that sits between the box and you."
    expect: {understood: true, command: pick_up, object: b02}
  - id: d3-083
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, behind, perspective, colour]
    holding: null
    context: []
    text: "Pick up the green block behind the box, seen from where I stand."
    expect: {understood: true, command: pick_up, object: b02}
  - id: d3-084
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, left_of, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block to the left of the box, my left."
    expect: {understood: true, command: pick_up, object: b03}
  - id: d3-085
    scene: scenes/fresh3_around_box.yaml
    voice: careless
    tags: [relation, right_of, perspective, typo]
    holding: null
    context: []
    text: "the block rite next to the box on ur right"
    expect: {understood: true, command: pick_up, object: b03}
  - id: d3-086
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [relation, next_to, perspective, colour]
    holding: null
    context: []
    text: "Get the green block right next to the box on your left side."
    expect: {understood: true, command: pick_up, object: b04}
  - id: d3-087
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [relation, right_of, perspective, colour]
    holding: null
    context: []
    text: "See the red block sitting just in front of the box? There's a green one to its right, my right. Could you take that green one?"
    expect: {understood: true, command: pick_up, object: b06}
  - id: d3-088
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block farthest from me."
    expect: {understood: true, command: pick_up, object: b07}
  - id: d3-089
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the red block closest to you."
    expect: {understood: true, command: pick_up, object: b07}
  - id: d3-090
    scene: scenes/fresh3_around_box.yaml
    voice: terse
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "green closest to me"
    expect: {understood: true, command: pick_up, object: b06}
  - id: d3-091
    scene: scenes/fresh3_around_box.yaml
    voice: precise
    tags: [ordinal, superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the second closest green block to me."
    expect: {understood: true, command: pick_up, object: b04}
  - id: d3-092
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [superlative, relation, colour]
    holding: null
    context: []
    text: "Take the red block closest to the yellow cup on my left."
    expect: {understood: true, command: pick_up, object: b03}
  - id: d3-093
    scene: scenes/fresh3_around_box.yaml
    voice: polite
    tags: [region, perspective, category]
    holding: null
    context: []
    text: "Could you please hand me the yellow cup in the corner on my left?"
    expect: {understood: true, command: pick_up, object: b09}
  - id: d3-094
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [colour, category, perspective]
    holding: null
    context: []
    text: "Pick up the yellow cup on your left."
    expect: {understood: true, command: pick_up, object: b10}
  - id: d3-095
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [category, ambiguous]
    holding: null
    context: []
    text: "Pick up the yellow cup."
    expect: {ambiguous: true}
  - id: d3-096
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [category]
    holding: null
    context: []
    text: "Pick up the box."
    expect: {understood: true, command: pick_up, object: b00}
  - id: d3-097
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [surrounded, relative_clause, 'on']
    holding: null
    context: []
    text: "There's a thing in the middle that's got blocks all around it. I want the block that's sitting on top of that thing."
    expect: {understood: true, command: pick_up, object: b05}
  - id: d3-098
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [group, lone, colour, region]
    holding: null
    context: []
    text: "Pick up the red block that's off on its own, away from the box."
    expect: {understood: true, command: pick_up, object: b07}
  - id: d3-099
    scene: scenes/fresh3_around_box.yaml
    voice: polite
    tags: [negation, superlative, colour]
    holding: null
    context: []
    text: "Could you pick up whichever green block is furthest from me? Not any of the ones by the box."
    expect: {understood: true, command: pick_up, object: b08}
  - id: d3-100
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the blue block."
    expect: {understood: false}
  - id: d3-101
    scene: scenes/fresh3_around_box.yaml
    voice: terse
    tags: [category, abstain]
    holding: null
    context: []
    text: "the laptop"
    expect: {understood: false}
  - id: d3-102
    scene: scenes/fresh3_around_box.yaml
    voice: careless
    tags: [colour, category, abstain, typo]
    holding: null
    context: []
    text: "grab the purpel cup"
    expect: {understood: false}
  - id: d3-103
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [ordinal, abstain, colour]
    holding: null
    context: []
    text: "Pick up the fifth red block from my left."
    expect: {understood: false}
  - id: d3-104
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [placement, 'on']
    holding: b02
    context: []
    text: "Put it on the box."
    expect: {understood: true, command: place, object: b02, reference: b00, relation: 'on'}
  - id: d3-105
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [placement, next_to]
    holding: b07
    context: []
    text: "Put it next to the yellow cup on my right."
    expect: {understood: true, command: place, object: b07, reference: b10, relation: next_to}
  - id: d3-106
    scene: scenes/fresh3_around_box.yaml
    voice: precise
    tags: [placement, relation, perspective, distance]
    holding: b04
    context: []
    text: "Place it twenty centimetres to the right of the box, from your side."
    expect: {understood: true, command: place, object: b04, reference: b00, relation: right_of, perspective: robot, distance_m: 0.2}
  - id: d3-107
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [placement, away_from]
    holding: b03
    context: []
    text: "Just put it down somewhere well away from the box, I don't care where exactly."
    expect: {understood: true, command: place, object: b03, reference: b00, relation: away_from}
  - id: d3-108
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [negation, placement, 'on']
    holding: b01
    context: []
    text: "Put it down, but not on the box."
    expect: {understood: true, command: place, object: b01, negated: true, avoid: [b00]}
  - id: d3-109
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [move, distance]
    holding: b06
    context: []
    text: "Move it half a metre towards you."
    expect: {understood: true, command: move, object: b06, direction: back, distance_m: 0.5}
  - id: d3-110
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [move, perspective]
    holding: b08
    context: []
    text: "Move it a little to my right."
    expect: {understood: true, command: move, object: b08, direction: left}
  - id: d3-111
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [orientation, keep]
    holding: b09
    context: []
    text: "Keep it upright."
    expect: {understood: true, command: keep, object: b09, orientation: upright}
  - id: d3-112
    scene: scenes/fresh3_around_box.yaml
    voice: polite
    tags: [pick_and_place, orientation]
    holding: null
    context: []
    text: "Please pick up the yellow cup on my right and set it down upside down on the box."
    expect: {object: b10, reference: b00, relation: 'on', orientation: upside_down}
  - id: d3-113
    scene: scenes/fresh3_around_box.yaml
    voice: plain
    tags: [conversation, correction]
    holding: null
    context: ["Pick up the red block on the box."]
    text: "No, the other red one, the one in front of the box, near me."
    expect: {understood: true, command: pick_up, object: b01}
  - id: d3-114
    scene: scenes/fresh3_around_box.yaml
    voice: chatty
    tags: [conversation, placement, in_front_of, perspective]
    holding: b02
    context: ["Pick up the green block between the box and you."]
    text: "Great, now put it down in front of the box, on my side."
    expect: {understood: true, command: place, object: b02, reference: b00, relation: in_front_of, perspective: speaker}
  - id: d3-115
    scene: scenes/fresh3_grid.yaml
    voice: terse
    tags: [size, colour]
    holding: null
    context: []
    text: "big orange block"
    expect: {understood: true, command: pick_up, object: n01}
  - id: d3-116
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, colour]
    holding: null
    context: []
    text: "Pick up the small orange block."
    expect: {understood: true, command: pick_up, object: n03}
  - id: d3-117
    scene: scenes/fresh3_grid.yaml
    voice: careless
    tags: [size, colour, typo]
    holding: null
    context: []
    text: "the lil purple one"
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-118
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, colour]
    holding: null
    context: []
    text: "Pick up the largest purple block."
    expect: {understood: true, command: pick_up, object: n06}
  - id: d3-119
    scene: scenes/fresh3_grid.yaml
    voice: polite
    tags: [size, colour]
    holding: null
    context: []
    text: "Would you pass me the smaller of the two white blocks?"
    expect: {understood: true, command: pick_up, object: n04}
  - id: d3-120
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, colour, superlative]
    holding: null
    context: []
    text: "Pick up the biggest white block."
    expect: {understood: true, command: pick_up, object: n09}
  - id: d3-121
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [size, colour, ambiguous]
    holding: null
    context: []
    text: "Pick up the medium sized orange block."
    expect: {ambiguous: true}
  - id: d3-122
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [row, colour]
    holding: null
    context: []
    text: "Pick up the orange block in the middle row."
    expect: {understood: true, command: pick_up, object: n05}
  - id: d3-123
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [row, colour, perspective]
    holding: null
    context: []
    text: "Take the orange block in the row nearest to you."
    expect: {understood: true, command: pick_up, object: n08}
  - id: d3-124
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [superlative, relation, colour]
    holding: null
    context: []
    text: "Pick up the orange block closest to the pink cup."
    expect: {understood: true, command: pick_up, object: n03}
  - id: d3-125
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [ordinal, row, perspective]
    holding: null
    context: []
    text: "In the row closest to me, pick up the second block from my left."
    expect: {understood: true, command: pick_up, object: n02}
  - id: d3-126
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [ordinal, row, perspective]
    holding: null
    context: []
    text: "Pick up the third block from my left in the front row."
    expect: {understood: true, command: pick_up, object: n03}
  - id: d3-127
    scene: scenes/fresh3_grid.yaml
    voice: terse
    tags: [ordinal, row, perspective, abstain]
    holding: null
    context: []
    text: "4th block from my left in the front row"
    expect: {understood: false}
  - id: d3-128
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [ordinal, row, perspective]
    holding: null
    context: []
    text: "Pick up the first block from your left in the back row."
    expect: {understood: true, command: pick_up, object: n09}
  - id: d3-129
    scene: scenes/fresh3_grid.yaml
    voice: careless
    tags: [ordinal, row, perspective, typo]
    holding: null
    context: []
    text: "middle row, 3rd from ur right"
    expect: {understood: true, command: pick_up, object: n06}
  - id: d3-130
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [region, map_words, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the block in the top left corner of the grid."
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-131
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [region, map_words, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the block at the bottom right of the grid."
    expect: {understood: true, command: pick_up, object: n03}
  - id: d3-132
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [region, map_words, unattributed_perspective]
    holding: null
    context: []
    text: "Pick up the block at the bottom left of the grid."
    expect: {understood: true, command: pick_up, object: n01}
  - id: d3-133
    scene: scenes/fresh3_grid.yaml
    voice: chatty
    tags: [relation, behind, perspective, colour]
    holding: null
    context: []
    text: "See the purple one in the front row, the normal-sized one? Give me the block that's directly behind it from where I'm standing."
    expect: {understood: true, command: pick_up, object: n04}
  - id: d3-134
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [relation, in_front_of, perspective, size]
    holding: null
    context: []
    text: "Pick up the block in front of the big white block, from my side."
    expect: {understood: true, command: pick_up, object: n05}
  - id: d3-135
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the white block closest to me."
    expect: {understood: true, command: pick_up, object: n04}
  - id: d3-136
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Pick up the purple block nearest to you."
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-137
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [superlative, perspective, colour, ambiguous]
    holding: null
    context: []
    text: "Pick up the orange block farthest from you."
    expect: {ambiguous: true}
  - id: d3-138
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [between, size, row]
    holding: null
    context: []
    text: "Pick up the block between the big orange one and the small orange one."
    expect: {understood: true, command: pick_up, object: n02}
  - id: d3-139
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [between, row, size]
    holding: null
    context: []
    text: "In the middle row, take the block between the white one and the large purple one."
    expect: {understood: true, command: pick_up, object: n05}
  - id: d3-140
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [category]
    holding: null
    context: []
    text: "Pick up the pink cup."
    expect: {understood: true, command: pick_up, object: n10}
  - id: d3-141
    scene: scenes/fresh3_grid.yaml
    voice: terse
    tags: [category, colour, abstain]
    holding: null
    context: []
    text: "the orange cup"
    expect: {understood: false}
  - id: d3-142
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the green block."
    expect: {understood: false}
  - id: d3-143
    scene: scenes/fresh3_grid.yaml
    voice: polite
    tags: [placement, relation, in_front_of]
    holding: n07
    context: []
    text: "Please put it down in front of the pink cup."
    expect: {understood: true, command: place, object: n07, reference: n10, relation: in_front_of}
  - id: d3-144
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [placement, relation, perspective, distance]
    holding: n03
    context: []
    text: "Put it 10 centimetres to the left of the big white block, your left."
    expect: {understood: true, command: place, object: n03, reference: n09, relation: left_of, perspective: robot, distance_m: 0.1}
  - id: d3-145
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [placement, between, row]
    holding: n05
    context: []
    text: "Put it between the purple block and the small orange block in the front row."
    expect: {understood: true, command: place, object: n05, relation: between}
  - id: d3-146
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [move, distance, perspective]
    holding: n08
    context: []
    text: "Move it 20 cm to my left."
    expect: {understood: true, command: move, object: n08, direction: right, distance_m: 0.2}
  - id: d3-147
    scene: scenes/fresh3_grid.yaml
    voice: careless
    tags: [move, perspective]
    holding: n04
    context: []
    text: "now push it away from me abit"
    expect: {understood: true, command: move, object: n04, direction: back}
  - id: d3-148
    scene: scenes/fresh3_grid.yaml
    voice: chatty
    tags: [speed, placement, next_to]
    holding: n09
    context: []
    text: "Okay, carefully now, go slow, and set it down right beside the pink cup."
    expect: {understood: true, command: place, object: n09, reference: n10, relation: next_to, speed: slow}
  - id: d3-149
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [conversation, correction, size]
    holding: null
    context: ["Pick up the big purple block."]
    text: "No, the small one."
    expect: {understood: true, command: pick_up, object: n07}
  - id: d3-150
    scene: scenes/fresh3_grid.yaml
    voice: plain
    tags: [conversation, negation, colour]
    holding: null
    context: ["Pick up an orange block."]
    text: "Not that one, the big one."
    expect: {understood: true, command: pick_up, object: n01}
  - id: d3-151
    scene: scenes/fresh3_grid.yaml
    voice: chatty
    tags: [group, one_of, colour]
    holding: null
    context: []
    text: "Just grab one of the orange blocks in the back two rows, whichever is easiest for you."
    expect: {understood: true, ambiguous: false}
  - id: d3-152
    scene: scenes/fresh3_grid.yaml
    voice: precise
    tags: [long, row, ordinal, negation]
    holding: null
    context: []
    text: "The blocks are laid out in three rows of four places, with a few places empty. Look at the row in the middle, skip the white block, and pick up the block that comes after it when you go towards my right."
    expect: {understood: true, command: pick_up, object: n05}
  - id: d3-153
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [size, colour]
    holding: null
    context: []
    text: "Pick up the bigger yellow block."
    expect: {understood: true, command: pick_up, object: c08}
  - id: d3-154
    scene: scenes/fresh3_containers.yaml
    voice: terse
    tags: [size, colour]
    holding: null
    context: []
    text: "little yellow block"
    expect: {understood: true, command: pick_up, object: c07}
  - id: d3-155
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [colour, category, ambiguous]
    holding: null
    context: []
    text: "Pick up the blue bowl."
    expect: {ambiguous: true}
  - id: d3-156
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [size, category]
    holding: null
    context: []
    text: "Pick up the small bowl."
    expect: {understood: true, command: pick_up, object: c02}
  - id: d3-157
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [superlative, perspective, category]
    holding: null
    context: []
    text: "Pick up the bowl closest to me."
    expect: {understood: true, command: pick_up, object: c03}
  - id: d3-158
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [relation, 'on', stack]
    holding: null
    context: []
    text: "Pick up the mug on top of the books."
    expect: {understood: true, command: pick_up, object: c06}
  - id: d3-159
    scene: scenes/fresh3_containers.yaml
    voice: precise
    tags: [relative_clause, stack]
    holding: null
    context: []
    text: "Take the book that the mug is sitting on."
    expect: {understood: true, command: pick_up, object: c05}
  - id: d3-160
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [stack, colour]
    holding: null
    context: []
    text: "Pick up the red book."
    expect: {understood: true, command: pick_up, object: c04}
  - id: d3-161
    scene: scenes/fresh3_containers.yaml
    voice: careless
    tags: [stack, typo]
    holding: null
    context: []
    text: "the book at the botom of the pile"
    expect: {understood: true, command: pick_up, object: c04}
  - id: d3-162
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [relation, next_to, category]
    holding: null
    context: []
    text: "Pick up the bowl next to the box."
    expect: {understood: true, command: pick_up, object: c02}
  - id: d3-163
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [category, container]
    holding: null
    context: []
    text: "Pick up the box."
    expect: {understood: true, command: pick_up, object: c01}
  - id: d3-164
    scene: scenes/fresh3_containers.yaml
    voice: terse
    tags: [category]
    holding: null
    context: []
    text: "plate"
    expect: {understood: true, command: pick_up, object: c09}
  - id: d3-165
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [relation, next_to, size]
    holding: null
    context: []
    text: "Pick up the block next to the big bowl."
    expect: {understood: true, command: pick_up, object: c08}
  - id: d3-166
    scene: scenes/fresh3_containers.yaml
    voice: polite
    tags: [superlative, perspective, colour]
    holding: null
    context: []
    text: "Could you get me the yellow block that's closest to you?"
    expect: {understood: true, command: pick_up, object: c07}
  - id: d3-167
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [placement, in, size]
    holding: c07
    context: []
    text: "Put it in the big bowl."
    expect: {understood: true, command: place, object: c07, reference: c03, relation: in}
  - id: d3-168
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [placement, in, size]
    holding: c08
    context: []
    text: "Put it in the smaller bowl."
    expect: {understood: true, command: place, object: c08, reference: c02, relation: in}
  - id: d3-169
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [placement, in, container]
    holding: c07
    context: []
    text: "Put it in the box."
    expect: {understood: true, command: place, object: c07, reference: c01, relation: in}
  - id: d3-170
    scene: scenes/fresh3_containers.yaml
    voice: chatty
    tags: [placement, 'on']
    holding: c08
    context: []
    text: "Alright, that one can go on the plate over on my right, thanks."
    expect: {understood: true, command: place, object: c08, reference: c09, relation: 'on'}
  - id: d3-171
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [placement, 'on', stack]
    holding: c07
    context: []
    text: "Put it on the green book."
    expect: {understood: true, command: place, object: c07, reference: c05, relation: 'on'}
  - id: d3-172
    scene: scenes/fresh3_containers.yaml
    voice: polite
    tags: [pick_and_place, in, size]
    holding: null
    context: []
    text: "Please pick up the small yellow block and drop it into the box."
    expect: {object: c07, reference: c01, relation: in}
  - id: d3-173
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [pick_and_place, 'on', stack]
    holding: null
    context: []
    text: "Take the mug off the books and put it on the plate."
    expect: {object: c06, reference: c09, relation: 'on'}
  - id: d3-174
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [negation, placement, in]
    holding: c08
    context: []
    text: "Don't put it in the box, put it in the big bowl."
    expect: {understood: true, command: place, object: c08, reference: c03, relation: in, negated: true, avoid: [c01]}
  - id: d3-175
    scene: scenes/fresh3_containers.yaml
    voice: careless
    tags: [negation, placement, in, typo]
    holding: c07
    context: []
    text: "put it in a bowl but not teh small one"
    expect: {understood: true, command: place, object: c07, reference: c03, relation: in, negated: true, avoid: [c02]}
  - id: d3-176
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [orientation, keep]
    holding: c06
    context: []
    text: "Keep the mug upright while you carry it."
    expect: {understood: true, command: keep, object: c06, orientation: upright}
  - id: d3-177
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [orientation, placement, 'on']
    holding: c06
    context: []
    text: "Put it on the plate on its side."
    expect: {understood: true, command: place, object: c06, reference: c09, relation: 'on', orientation: sideways}
  - id: d3-178
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [category, abstain]
    holding: null
    context: []
    text: "Pick up the laptop."
    expect: {understood: false}
  - id: d3-179
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [colour, abstain]
    holding: null
    context: []
    text: "Pick up the orange book."
    expect: {understood: false}
  - id: d3-180
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [conversation, correction, size]
    holding: null
    context: ["Pick up the big bowl."]
    text: "Actually no, the other bowl."
    expect: {understood: true, command: pick_up, object: c02}
  - id: d3-181
    scene: scenes/fresh3_containers.yaml
    voice: plain
    tags: [conversation, stop]
    holding: c06
    context: ["Pick up the white mug."]
    text: "Stop, stop."
    expect: {understood: true, command: stop}
  - id: d3-182
    scene: scenes/fresh3_containers.yaml
    voice: chatty
    tags: [long, stack, placement]
    holding: c08
    context: ["Pick up the big yellow block."]
    text: "Okay so now you're holding the big yellow block, I'd like it on top of the pile of books, but I mean on the green book, so you'll have to put it next to the mug up there, gently, slowly."
    expect: {understood: true, command: place, object: c08, reference: c05, relation: 'on', speed: slow}
