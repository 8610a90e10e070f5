# Tuning the walk on what a player asks of it: the command-course fitness (learn/walk_fitness.hpp)
# steers each candidate through straight walking, turns of 45 and 60 deg/s at full speed and 90
# deg/s at half speed, and a sideways walk, closed loop (walk_machine.heading), and rewards
# forward speed against turn and sideways errors, emergencies and falls. Its start values are
# the GA's eq. (10) walk (params/walk_ga_two_mass.yaml) and it tunes its timing, step, swing, torso, COM
# height and the turn shortening; the command's trims are the heading tracker's, not tuned.
#   strider-optimize --config params/optimize/walk_command_course.yaml --out runs/optimize/course
# It ran with the LQG's corrections on (walk.lqg.enabled: true); the shipped params/walk.yaml has
# them off, so to run it as it ran, give a parameter folder whose walk.yaml is
# params/walk_ga_two_mass.yaml, the base of its run (--params DIR).
optimize:
  method: ga
  fitness: command-course
  seed: 1
  generations: 40               # 40 + 39 x 38 = 1522 candidates
  repeats: 3
  threads: 2
  course:                       # f = -speed v + turn |e_turn| + lateral |e_lat| + emergency n (+ 100 if fallen)
    speed: 1.0                  # per m/s of forward speed in the full-speed segments
    turn: 1.0                   # per rad/s of turn-rate error
    lateral: 1.0                # per m/s of sideways-speed error
    emergency: 0.5              # per Emergency
    laps: 1                     # the 21 s course this many times in a row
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
    walk.single_support_s:                   {min: 0.09,   max: 0.14,  start: 0.10666196219193735}
    walk.command.step_length_m:              {min: 0.06,   max: 0.11,  start: 0.082628807249689337}
    walk.swing.height_m:                     {min: 0.015,  max: 0.05,  start: 0.030770951815108652}
    walk.torso.inclination_deg:              {min: -3,     max: 8,     start: 0.97698868890524526}
    walk.torso.amplitude_deg:                {min: -3,     max: 3,     start: -1.0998886901537444}
    walk.com.amplitude_m:                    {min: -0.003, max: 0.003, start: 0.00054692943361857142}
    walk.com.height_m:                       {min: 0.21,   max: 0.26,  start: 0.24}
    walk.footstep.nominal_foot_distance_m:   {min: 0.08,   max: 0.12,  start: 0.1}
    walk.footstep.turn_shortening_angle_deg: {min: 20,     max: 60,    start: 32}
