format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34969624420532991
  theta_minus: 0.35251070321098066
bezier:
  degree: 5
  coefficients:
    q31: [-0.60478295474041899, -0.85766942930940138, -0.1143989965979508, 0.24341062335708932, -0.015963826970891128, 0.13676086595732734]
    q32: [0.13676086595732734, -0.023929639624231586, 0.20517930833721834, -0.84674349921323111, -0.76190442381326906, -0.60478295474041899]
    q41: [0.091731001661460337, 0.45878529599417117, 0, 0, 1.2705494208814505e-21, 0.013057255098588788]
    q42: [0.013057255098588788, 0.15659495551503502, 1.4807931607322247, 1.3896747679823456, 0.087568334384460392, 0.091731001661460337]
properties:
  dtheta_plus: 0.79591289472588267
  step_length: 0.55000000000000004
  step_duration: 1.4054520832579696
  speed: 0.39133315646382516
  max_abs_torque: 51.785626215351563
  min_normal_force_mg: 0.97576894815525894
  max_friction_ratio: 0.49999874248464882
  swing_clearance_mid: 0.10099722374049996
  cost_of_transport: 0.15212259479877505
  torque_cost: 1262.2350455842945
  zero_dynamics_eigenvalue: 0.59720058122932096
  impact_friction_ratio: 0.29954295074002762
  liftoff_velocity: 0.37328424328328569
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1262.23
  max_constraint_violation: 2.06298e-06
  feasible: true
  evaluations: 1649
  seconds: 0.400848
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.04034e-06
  constraint.eigenvalue: -0.302799
  constraint.phase_velocity: -0.365614
  constraint.torque_q31: -0.881488
  constraint.torque_q32: -0.984723
  constraint.torque_q41: -0.985458
  constraint.torque_q42: -0.976362
  constraint.normal_force: -0.775768
  constraint.friction+: -8.69989e-07
  constraint.friction-: -0.387083
  constraint.torso: -0.560713
  constraint.contact_pull: 2.06298e-06
  constraint.reach: -0.4
  constraint.clearance: 2.72697e-09
  constraint.clearance_mid: -1.01994
  constraint.swing_descent: -4.49619
  constraint.touchdown_forward: -8.13022e-09
  constraint.impact_friction+: -0.76592
  constraint.impact_friction-: -0.192027
  constraint.liftoff: -0.261608
  constraint.speed_min: -0.304463
