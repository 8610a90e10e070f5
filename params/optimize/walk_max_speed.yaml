# The paper's GA (section 8.2): its eight walk parameters, fitness eq. (10) on the max-speed
# scenario (10 s forward walk, -|dx| + |dy| + 100 if the robot fell), 3 seeded repeats averaged.
# Names are key paths of params/walk.yaml (declared in include/strider/planning/walk_params.hpp
# and include/strider/control/walk_params.hpp); the start is a slow stable walk (T_ss 0.2 s,
# X 0.02 m per step: about 0.1 m/s, as the paper's 0.11 m/s start). Bounds lie inside the
# schema's ranges. A candidate the walk rejects at start-up (e.g. |A_z| (2 pi / T)^2 >= g)
# must score as a fall.
#   strider-optimize --config params/optimize/walk_max_speed.yaml --out runs/optimize/walk [--method cmaes]
optimize:
  method: ga
  fitness: max-speed            # learn/walk_fitness.hpp (eq. 10 on the embedded simulator)
  seed: 1
  generations: 150              # 40 + 149 x 38 = 5702 candidates (the paper ran 6000 iterations)
  repeats: 3
  threads: 2
  ga:
    population: 40
    elites: 2
    tournament_size: 3
    crossover: sbx
    crossover_rate: 0.9
    sbx_eta: 15
    mutation: polynomial
    mutation_rate: 0.125
    mutation_eta: 20
    initial_spread: 0.1
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:
    walk.single_support_s:       {min: 0.1,    max: 0.4,   start: 0.2}    # T_ss
    walk.command.step_length_m:  {min: 0.0,    max: 0.2,   start: 0.02}   # x (raises the footstep limit with it)
    walk.command.step_width_m:   {min: -0.03,  max: 0.03,  start: 0.0}    # y
    walk.command.step_angle_deg: {min: -5,     max: 5,     start: 0.0}    # alpha
    walk.swing.height_m:         {min: 0.01,   max: 0.06,  start: 0.03}   # z_sw
    walk.torso.inclination_deg:  {min: -5,     max: 15,    start: 0.0}    # TI_to
    walk.com.amplitude_m:        {min: -0.01,  max: 0.01,  start: 0.0}    # A_z
    walk.torso.amplitude_deg:    {min: -5,     max: 5,     start: 0.0}    # A_to
