# Examples of what the robot understands, one per phenomenon (README "What you can say").
# Same format as benchmarks/language_eval/ (scene paths relative to this file). Written for the
# README, not taken from the evaluation set; tests/test_what_you_can_say.py checks that every one
# of them is grounded as written here with the shipped model.
items:
  - {id: plain, tags: [plain], scene: ../scenarios/pick_red_put_on_plate.yaml,
     text: "pick up the red block and put it on the plate",
     expect: {command: pick_up, object: red_block, reference: plate, relation: "on"}}
  - {id: polite, tags: [politeness], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "could you please pick up the yellow block for me?", expect: {command: pick_up, object: yellow_1}}
  - {id: filler, tags: [fillers], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "um, okay so, grab the red block", expect: {command: pick_up, object: red_1}}
  - {id: typo, tags: [spelling], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "pik up the yelow block", expect: {command: pick_up, object: yellow_1}}
  - {id: question, tags: [question_as_request], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "can you hand me the red block?", expect: {command: pick_up, object: red_1}}
  - {id: want, tags: [want], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "I want the yellow block", expect: {command: pick_up, object: yellow_1}}
  - {id: setup, tags: [setup_sentence], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "There are two orange blocks. Take the one closest to me.", expect: {command: pick_up, object: orange_1}}
  - {id: ordinal_speaker, tags: [ordinal, perspective], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "pick up the second green block from my left", expect: {command: pick_up, object: green_3}}
  - {id: ordinal_robot, tags: [ordinal, perspective], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "pick up the second green block from your left", expect: {command: pick_up, object: green_2}}
  - {id: superlative_anchor, tags: [superlative], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "pick up the green block closest to the yellow block", expect: {command: pick_up, object: green_2}}
  - {id: relative_clause, tags: [relative_clause], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "pick up the orange block that is closest to you", expect: {command: pick_up, object: orange_2}}
  - {id: between, tags: [between], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "pick up the yellow block between the two blue ones", expect: {command: pick_up, object: yellow_1}}
  - {id: scene_spelling, tags: [spelling], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "grab the orng block closest to me", expect: {command: pick_up, object: orange_1}}
  - {id: long_instruction, tags: [long, setup_sentence], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "Okay, I'm tidying up the table after lunch. Could you grab the yellow block for me, and be careful, there isn't much room around it.",
     expect: {command: pick_up, object: yellow_1}}
  - {id: size_tie, tags: [size, ambiguous], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "pick up the biggest green block", expect: {ambiguous: true}}
  - {id: distance_words, tags: [number_words, placement], scene: ../scenarios/put_cube_10_inches_right_of_green.yaml,
     holding: cube, text: "set it down twenty centimetres to the left of the green block",
     expect: {command: place, object: cube, reference: green_block, relation: left_of, distance_m: 0.2}}
  - {id: speed_orientation, tags: [speed, orientation], scene: ../scenarios/put_cup_upright.yaml, holding: cup,
     text: "put it on the plate slowly and keep it upright",
     expect: {command: place, object: cup, reference: plate, relation: "on", speed: slow, orientation: upright}}
  - {id: in_container, tags: [container], scene: ../scenarios/put_block_in_bowl.yaml, holding: red_block,
     text: "put it in the bowl", expect: {command: place, object: red_block, reference: bowl, relation: "in"}}
  - {id: move, tags: [move, distance], scene: ../scenarios/put_cup_upright.yaml, holding: cup,
     text: "move up 10 cm", expect: {command: move, direction: up, distance_m: 0.1}}
  - {id: negation, tags: [negation], scene: ../scenarios/put_cube_dont_put_on_laptop.yaml, holding: cube,
     text: "don't put it on the laptop", expect: {command: place, negated: true, avoid: [laptop]}}
  - {id: stop, tags: [stop], scene: ../scenarios/put_cube_dont_put_on_laptop.yaml, holding: cube,
     text: "stop", expect: {command: stop}}
  - {id: correction, tags: [conversation], scene: ../scenarios/pick_red_on_my_left.yaml,
     context: ["pick up the red block on my left"], text: "no, the other one",
     expect: {command: pick_up, object: red_robot_left}}
  - {id: absent_colour, tags: [refusal], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "pick up the purple block", expect: {understood: false}}
  - {id: negative_distance, tags: [refusal], scene: ../scenarios/put_cup_upright.yaml, holding: cup,
     text: "move left -5 cm", expect: {understood: false}}
  - {id: ambiguous, tags: [ambiguity], scene: ../scenarios/pick_red_on_my_left.yaml,
     text: "pick up the red block", expect: {ambiguous: true}}
  - {id: manner_clause, tags: [speed], scene: ../scenarios/put_cup_upright.yaml, holding: cup,
     text: "put it on the plate. go slowly, it's full",
     expect: {command: place, object: cup, reference: plate, relation: "on", speed: slow}}
  - {id: keep_away_clause, tags: [negation], scene: ../scenarios/put_cube_dont_put_on_laptop.yaml, holding: cube,
     text: "put it on the table, and don't go anywhere near the laptop",
     expect: {command: place, object: cube, reference: table, relation: "on", avoid: [laptop]}}
  - {id: keep_it_away, tags: [negation], scene: ../scenarios/put_cube_dont_put_on_laptop.yaml, holding: cube,
     text: "keep it away from the laptop", expect: {negated: true, avoid: [laptop]}}
  - {id: corner_of_two_sides, tags: [region], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "pick up the top right block", expect: {command: pick_up, object: green_1}}
  - {id: bare_noun, tags: [terse], scene: ../scenarios/pick_red_put_on_plate.yaml,
     text: "red block, please", expect: {command: pick_up, object: red_block}}
  - {id: view_said_after, tags: [perspective, placement], scene: ../scenarios/put_cube_10_inches_right_of_green.yaml,
     holding: cube, text: "put it to the left of the green block, left from where I'm standing",
     expect: {command: place, object: cube, reference: green_block, relation: left_of, perspective: speaker}}
  - {id: intensifier, tags: [placement], scene: ../scenarios/put_cube_10_inches_right_of_green.yaml, holding: cube,
     text: "put it right next to the green block",
     expect: {command: place, object: cube, reference: green_block, relation: next_to}}
  - {id: question_of_possibility, tags: [question_as_request], scene: ../scenarios/pick_leftmost_green.yaml,
     text: "is there any way you could hand me the red block?", expect: {command: pick_up, object: red_1}}
  - {id: remark_contents, tags: [orientation, remark], scene: ../scenarios/put_cup_upright.yaml,
     holding: cup, text: "keep it upright, it has coffee in it", expect: {command: keep, object: cup, orientation: upright}}
  - {id: wait_correction, tags: [correction, negation], scene: ../scenarios/put_cup_upright.yaml,
     holding: cup, text: "wait, don't put it on the table, put it on the plate",
     expect: {command: place, object: cup, reference: plate, relation: "on", negated: true, avoid: [table]}}
  - {id: instead_sentence, tags: [negation], scene: ../scenarios/put_cube_dont_put_on_laptop.yaml,
     holding: cube, text: "Don't put it on the laptop. Put it on the table instead.",
     expect: {command: place, object: cube, reference: table, relation: "on", negated: true, avoid: [laptop]}}
  - {id: demonstrative, tags: [pronoun], scene: ../scenarios/put_block_in_bowl.yaml, holding: red_block,
     text: "mind putting that in the bowl?", expect: {command: place, object: red_block, reference: bowl, relation: "in"}}
  - {id: orientation_words, tags: [orientation], scene: ../scenarios/put_cup_upright.yaml, holding: cup,
     text: "lay it on the plate on its side",
     expect: {command: place, object: cup, reference: plate, relation: "on", orientation: sideways}}
