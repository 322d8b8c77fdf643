format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25001843466656359
  theta_minus: 0.25622597378177159
bezier:
  degree: 5
  coefficients:
    q31: [-0.40453364150079368, -0.29449119599951074, -0.13275077508019112, 0.16722201126761749, 0.018440924397924777, 0.12993631288797669]
    q32: [0.12993631288797669, 0.16114900260646992, -0.33509997251549378, -0.70986319598710834, -0.64861861428574019, -0.40453364150079368]
    q41: [0.14187269469708566, 0.14657633455299499, 2.6400545246170687e-15, 3.2078905893797747e-16, 1.2596546713556289e-15, 0.085421602816215247]
    q42: [0.085421602816215247, 0.22558513324056198, 1.7963264048237233, 0.98389279718072842, 0.31936607867357342, 0.14187269469708566]
properties:
  dtheta_plus: 0.89143364003230996
  step_length: 0.40000000000000002
  step_duration: 1.1232880465422106
  speed: 0.35609744199745558
  max_abs_torque: 39.924342038802365
  min_normal_force_mg: 0.80570873601083115
  max_friction_ratio: 0.47996030799324196
  swing_clearance_mid: 0.093931099256557071
  cost_of_transport: 0.12037771992783379
  torque_cost: 411.47276185288916
  zero_dynamics_eigenvalue: 0.70010331773022993
  impact_friction_ratio: 0.17865668699251225
  liftoff_velocity: 0.35602874534779771
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 411.472
  max_constraint_violation: 4.20518e-06
  feasible: true
  evaluations: 486
  seconds: 0.0827256
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -1.48314e-06
  constraint.eigenvalue: -0.199897
  constraint.phase_velocity: -0.580714
  constraint.torque_q31: -0.929157
  constraint.torque_q32: -0.984326
  constraint.torque_q41: -0.981053
  constraint.torque_q42: -0.991206
  constraint.normal_force: -0.605707
  constraint.friction+: -0.0161451
  constraint.friction-: -0.336901
  constraint.torso: -0.850357
  constraint.contact_pull: 4.20518e-06
  constraint.reach: -0.4
  constraint.clearance: -3.47697e-09
  constraint.clearance_mid: -0.878622
  constraint.swing_descent: -3.64301
  constraint.touchdown_forward: -5.15415e-08
  constraint.impact_friction+: -0.668078
  constraint.impact_friction-: -0.316335
  constraint.liftoff: -0.300923
  constraint.speed_min: -0.187009
