format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18239088496972694
  theta_minus: 0.48036850953179411
bezier:
  degree: 5
  coefficients:
    q31: [0.070266392534132582, -0.36742254896157123, 0.42068950536372729, 0.0094114354682951068, 0.45003542784546119, 0.18798511673979418]
    q32: [0.18798511673979418, -0.66912856573123292, -0.89167702526565262, -1.0240691865739848, -0.0088121598700670167, 0.070266392534132582]
    q41: [0.10991865940828084, -0.36247150435547204, 0.39744078066516847, 0.81639485293056457, 0.88399868640076129, 1.2]
    q42: [1.2, 1.5397500011506431, 1.8, 1.7719901477331863, 0.62244030962717922, 0.10991865940828084]
properties:
  dtheta_plus: 0.344742402314409
  step_length: 0.45000000000000012
  step_height: -0.20000000000000001
  step_duration: 1.3940059071952486
  speed: 0.32281068371180999
  max_abs_torque: 105.65636320974953
  min_normal_force_mg: 0.96929897369702622
  max_friction_ratio: 0.11964139214835995
  swing_clearance_mid: 0.1921047029099987
  cost_of_transport: 0.63436978128891175
  torque_cost: 5872.093990533097
  zero_dynamics_eigenvalue: 0.41952988322072265
  impact_friction_ratio: 0.1287386321163343
  liftoff_velocity: 0.34807063474238004
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5872.09
  max_constraint_violation: 3.80547e-06
  feasible: true
  evaluations: 2125
  seconds: 0.508131
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.33086e-06
  constraint.eigenvalue: -0.48047
  constraint.phase_velocity: -0.000161726
  constraint.torque_q31: -0.748446
  constraint.torque_q32: -0.986763
  constraint.torque_q41: -0.504202
  constraint.torque_q42: -0.998005
  constraint.normal_force: -0.76992
  constraint.friction+: -0.41235
  constraint.friction-: -0.468134
  constraint.torso: -0.34953
  constraint.contact_pull: 3.80547e-06
  constraint.reach: -0.4
  constraint.clearance: 8.65974e-13
  constraint.corner_previous_front: 7.64999e-12
  constraint.corner_current_front: -4.21095
  constraint.clearance_mid: -2.84209
  constraint.swing_descent: -8.31113
  constraint.touchdown_forward: 1.36002e-12
  constraint.impact_friction+: -0.623592
  constraint.impact_friction-: -0.368223
  constraint.liftoff: -0.255933
  constraint.speed_min: -0.0760687
