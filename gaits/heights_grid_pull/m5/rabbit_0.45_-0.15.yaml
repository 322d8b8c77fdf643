format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24508440791996311
  theta_minus: 0.39027883493370924
bezier:
  degree: 5
  coefficients:
    q31: [-0.2597240032262732, -0.31554938224198426, -0.19013394439531595, 0.7637760387345417, -0.084070048327055363, -0.11186637761351931]
    q32: [-0.11186637761351931, -0.30839172194265269, -0.70456624698632919, -0.093843143894581288, -0.5012598167054737, -0.2597240032262732]
    q41: [0.16152957314252861, -0.063889847157658025, 1.0750039240739148e-20, 0.28216748295868727, 0.97666827180231186, 1.1365408076243655]
    q42: [1.1365408076243655, 1.1692322155923465, 1.4878848012574208, 0.87476422491203865, 0.61428831601716327, 0.16152957314252861]
properties:
  dtheta_plus: 0.59159850896842769
  step_length: 0.4499999999999999
  step_height: -0.14999999999999999
  step_duration: 1.4487192366616863
  speed: 0.31061919287890744
  max_abs_torque: 68.954146492138079
  min_normal_force_mg: 0.88363546018560946
  max_friction_ratio: 0.49999999682977553
  swing_clearance_mid: 0.10007687884843336
  cost_of_transport: 0.44200787676884989
  torque_cost: 3436.5218483205322
  zero_dynamics_eigenvalue: 0.47441958141225993
  impact_friction_ratio: 0.16483171004806091
  liftoff_velocity: 0.31546749221073894
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3436.52
  max_constraint_violation: 2.25117e-06
  feasible: true
  evaluations: 1411
  seconds: 0.312463
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: -1.78556e-06
  constraint.eigenvalue: -0.42558
  constraint.phase_velocity: -0.00017091
  constraint.torque_q31: -0.934128
  constraint.torque_q32: -0.980021
  constraint.torque_q41: -0.790005
  constraint.torque_q42: -0.998343
  constraint.normal_force: -0.683888
  constraint.friction+: 2.93834e-07
  constraint.friction-: -0.423717
  constraint.torso: -0.554596
  constraint.contact_pull: 2.25117e-06
  constraint.reach: -0.4
  constraint.clearance: -1.95455e-12
  constraint.corner_previous_front: -1.01114e-11
  constraint.corner_current_front: -1.8291
  constraint.clearance_mid: -1.00154
  constraint.swing_descent: -6.55704
  constraint.touchdown_forward: 1.62001e-11
  constraint.impact_friction+: -0.65598
  constraint.impact_friction-: -0.330706
  constraint.liftoff: -0.209013
  constraint.speed_min: -0.035427
