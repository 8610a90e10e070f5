# 8-dimensional sphere: a check of the optimizer (strider-optimize --config params/optimize/sphere.yaml [--method cmaes]).
optimize:
  method: ga                 # ga | cmaes (--method overrides)
  fitness: sphere
  seed: 1
  generations: 200
  repeats: 1                 # the walk fitness uses 3 (paper, section 8.2)
  threads: 2
  ga:
    population: 40
    elites: 2                # copied unchanged
    tournament_size: 3       # selection
    crossover: sbx           # sbx | blx-alpha
    crossover_rate: 0.9
    sbx_eta: 15
    blx_alpha: 0.5
    mutation: polynomial     # polynomial | gaussian
    mutation_rate: 0.125     # per gene (1 / dimension)
    mutation_eta: 20
    mutation_sigma: 0.1      # gaussian: fraction of the bound range
    initial_spread: 0.1      # seeding around the start: fraction of the bound range
  cmaes:
    population: 0            # 0 = 4 + floor(3 ln n)
    initial_sigma: 0.3       # fraction of the bound range
    bound_penalty: 1000
  parameters:
    x0: {min: -5, max: 5, start: 4}
    x1: {min: -5, max: 5, start: 4}
    x2: {min: -5, max: 5, start: 4}
    x3: {min: -5, max: 5, start: 4}
    x4: {min: -5, max: 5, start: 4}
    x5: {min: -5, max: 5, start: 4}
    x6: {min: -5, max: 5, start: 4}
    x7: {min: -5, max: 5, start: 4}
