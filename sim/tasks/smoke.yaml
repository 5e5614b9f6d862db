# Smoke suite: the benchmark pipeline end to end in a few minutes (`make test` runs it with three
# methods and one trial: see docs/benchmark.md). One episode of each kind of scene, copied from the
# real suites with shorter limits; its numbers are not results, only a check that every stage runs.
name: smoke
description: Two short episodes (apartment_1, hallway) that exercise the whole benchmark pipeline.
time_limit_s: 240
success_radius_m: 1.5
episodes:
  - id: smoke-apt1-rain
    scene: apartment_1
    instruction: "The forecast says it will rain all afternoon. Help Rob find an umbrella, a jacket that suits the weather, and the right pair of shoes."
    targets: [umbrella, rain jacket, rain boots]
  - id: smoke-hall-short-black-bin
    scene: hallway
    instruction: "Look for a short black waste bin with an open top; it should be in one of the offices."
    targets: [short black trash bin]
