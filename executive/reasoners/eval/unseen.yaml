# Unseen instructions: their phrasing AND their concepts are absent from knowledge.yaml.
# Written before the knowledge base and the embedded reasoner were tuned; never add these concepts
# (wine opening, sewing, reaching high places, tyre inflation, astronomy, pests, smoothies, knitting,
# chess, graduation gifts, forklifts, hydrants, laundry-room items, photo albums, folding chairs,
# tennis, kites, romantic dinners, bird photography, serving soup) to the knowledge base.
#
# Fields: instruction; kind (implicit | hierarchical | social | multi_target | description | count);
# targets: canonical names or {name, attributes (must be kept), count (default 1)};
# room_hint (optional, scored separately from target-set accuracy).
instructions:
  - instruction: "The guests are here and the wine bottle is still corked. Find something to open it."
    kind: implicit
    targets: [corkscrew]
  - instruction: "A button came off my shirt. Find what I need to sew it back on."
    kind: implicit
    targets: [needle, thread]
  - instruction: "The bulb in the hallway ceiling burned out and I can't reach it. Find something to stand on."
    kind: implicit
    targets: [ladder]
  - instruction: "My bicycle tire is flat; find something to inflate it."
    kind: implicit
    targets: [bicycle pump]
  - instruction: "Let's look at the craters on the moon tonight."
    kind: implicit
    targets: [telescope]
  - instruction: "A mouse keeps getting into the pantry. Find something to catch it."
    kind: implicit
    targets: [mousetrap]
  - instruction: "I'd like to blend some fruit into a smoothie for breakfast."
    kind: implicit
    targets: [blender]
  - instruction: "Grandma wants to knit a scarf this evening; get her supplies."
    kind: implicit
    targets: [yarn, knitting needles]
  - instruction: "Before the chess tournament starts, locate the chessboard, a stopwatch and a notepad."
    kind: multi_target
    targets: [chessboard, stopwatch, notepad]
  - instruction: "We are celebrating my sister's graduation, find a bouquet of flowers and a greeting card."
    kind: social
    targets: [bouquet, greeting card]
  - instruction: "Somewhere in the warehouse there is a huge rusty yellow forklift. Navigate to it."
    kind: description
    targets: [{name: forklift, attributes: [huge, rusty, yellow]}]
    room_hint: warehouse
  - instruction: "Look for the short red fire hydrant next to the parking lot."
    kind: description
    targets: [{name: fire hydrant, attributes: [short, red]}]
  - instruction: "There seems to be a woman in a green dress by the fountain; go to her."
    kind: description
    targets: [{name: woman, attributes: [green]}]
  - instruction: "Search the laundry room for a clothes hanger and a lint roller."
    kind: hierarchical
    targets: [clothes hanger, lint roller]
    room_hint: laundry room
  - instruction: "Head to the attic and look for the old photo albums."
    kind: hierarchical
    targets: [{name: photo album, attributes: [old]}]
    room_hint: attic
  - instruction: "Find two folding chairs for the guests on the patio."
    kind: count
    targets: [{name: folding chair, count: 2}]
  - instruction: "I want to play a round of tennis this afternoon, find the equipment."
    kind: implicit
    targets: [tennis racket, tennis ball]
  - instruction: "The kids want to fly something in the windy park today."
    kind: implicit
    targets: [kite]
  - instruction: "It's our romantic anniversary dinner tonight; find something to set the mood on the table."
    kind: social
    targets: [candle]
  - instruction: "I want to take pictures of the birds in the garden from far away."
    kind: implicit
    targets: [camera]
  - instruction: "The soup is ready and I need to ladle it into the bowls."
    kind: implicit
    targets: [ladle]
