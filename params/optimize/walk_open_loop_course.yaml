# Tuning the walk without the LQG's corrections (walk.lqg.enabled: false) on the command course and
# a minute of the stability course (learn/walk_fitness.hpp, command-course with
# optimize.course.stability_s), the course's path speed weighted 2. The start values are the best
# walk of a first course run with the LQG on (docs/walk_tracking.md, "The LQG's corrections cost
# speed"); this run made params/walk_ga_open_loop.yaml, the default before the speed walk (1142
# candidates on 2 threads; its wall time in the docs). The base file must have the LQG off, as
# the shipped params/walk.yaml has:
#   strider-optimize --config params/optimize/walk_open_loop_course.yaml --out runs/optimize/open-loop-course
optimize:
  method: ga
  fitness: command-course
  seed: 12
  generations: 40               # 30 + 39 x 28 = 1122 candidates
  repeats: 3
  threads: 2
  course:                       # f = -speed v + turn |e_turn| + lateral |e_lat| + emergency n - stability v_s (+ 100 if fallen)
    speed: 1.0                  # per m/s of forward speed in the command course's full-speed segments
    turn: 1.0                   # per rad/s of turn-rate error
    lateral: 1.0                # per m/s of sideways-speed error
    emergency: 1.0              # per Emergency (both courses)
    laps: 1                     # the 21 s command course once
    stability_s: 60             # then 60 s of the stability course
    stability: 2.0              # per m/s of path speed on it
  ga:
    population: 30
    elites: 2
    tournament_size: 3
    crossover: sbx
    crossover_rate: 0.9
    sbx_eta: 15
    mutation: polynomial
    mutation_rate: 0.125
    mutation_eta: 20
    initial_spread: 0.15
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:
    walk.single_support_s:                   {min: 0.085,  max: 0.14,  start: 0.10116813896768964}
    walk.double_support_s:                   {min: 0.0,    max: 0.04,  start: 0.0}
    walk.command.step_length_m:              {min: 0.06,   max: 0.13,  start: 0.0858771397966148}
    walk.swing.height_m:                     {min: 0.015,  max: 0.05,  start: 0.032481006726954566}
    walk.torso.inclination_deg:              {min: -3,     max: 8,     start: 0.027758450696566128}
    walk.torso.amplitude_deg:                {min: -3,     max: 3,     start: -0.9951755252642785}
    walk.com.amplitude_m:                    {min: -0.004, max: 0.004, start: 0.00040211116615874825}
    walk.com.height_m:                       {min: 0.225,  max: 0.26,  start: 0.24308593324570985}
    walk.footstep.nominal_foot_distance_m:   {min: 0.08,   max: 0.12,  start: 0.10047720714552874}
    walk.footstep.turn_shortening_angle_deg: {min: 20,     max: 90,    start: 42.190910308243744}
    walk.arms.amplitude_deg:                 {min: -20,    max: 20,    start: 5.174664961279218}
