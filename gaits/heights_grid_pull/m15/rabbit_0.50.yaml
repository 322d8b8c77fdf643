format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31642162981143201
  theta_minus: 0.31960615212750293
bezier:
  degree: 5
  coefficients:
    q31: [-0.5370393582262073, -0.63448647233835187, -0.17882702929572797, 0.16943166062100842, -0.022051256673507387, 0.13545249632147141]
    q32: [0.13545249632147141, 0.110090140754799, -0.1323703963630132, -0.87854287270425535, -0.69578241097470306, -0.5370393582262073]
    q41: [0.093939733269741241, 0.37944056784528246, 0, 0, 0, 0.021011588052253651]
    q42: [0.021011588052253651, 0.1309839851293968, 1.6777552151870554, 1.4283480059128908, 0.075759600545610192, 0.093939733269741241]
properties:
  dtheta_plus: 0.88349435029789092
  step_length: 0.5
  step_duration: 1.2252975720794699
  speed: 0.408064140004328
  max_abs_torque: 42.026391953862692
  min_normal_force_mg: 0.92461966306066246
  max_friction_ratio: 0.49999999162671838
  swing_clearance_mid: 0.10908184448156971
  cost_of_transport: 0.1265634815708947
  torque_cost: 757.05707824681224
  zero_dynamics_eigenvalue: 0.63930167883403843
  impact_friction_ratio: 0.26442137238331398
  liftoff_velocity: 0.38203086071454073
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 757.055
  max_constraint_violation: 3.81759e-06
  feasible: true
  evaluations: 5994
  seconds: 1.53198
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.64679e-06
  constraint.eigenvalue: -0.260698
  constraint.phase_velocity: -0.93811
  constraint.torque_q31: -0.921501
  constraint.torque_q32: -0.987128
  constraint.torque_q41: -0.980547
  constraint.torque_q42: -0.970452
  constraint.normal_force: -0.724619
  constraint.friction+: 7.23503e-07
  constraint.friction-: -0.346925
  constraint.torso: -0.676901
  constraint.contact_pull: 3.81759e-06
  constraint.reach: -0.4
  constraint.clearance: -3.35222e-09
  constraint.clearance_mid: -1.18164
  constraint.swing_descent: -3.97763
  constraint.touchdown_forward: -1.5697e-08
  constraint.impact_friction+: -0.739022
  constraint.impact_friction-: -0.227751
  constraint.liftoff: -0.277219
  constraint.speed_min: -0.360236
