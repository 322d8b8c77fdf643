format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21949389294512717
  theta_minus: 0.32174420538546894
bezier:
  degree: 5
  coefficients:
    q31: [-0.25512276292475161, -0.089409061944120599, -0.18897427238296274, 0.3799385110641908, -0.15600675608375977, -0.10582498689299824]
    q32: [-0.10582498689299824, -0.10284549378071656, -0.48633890477276842, -0.81618027190397502, -0.56890039820829152, -0.25512276292475161]
    q41: [0.14358599703992839, -0.068400772999442333, 0, 0.18640657775440234, 0.77525704094831882, 0.92746664163761383]
    q42: [0.92746664163761383, 1.0071336700779923, 1.1124814732759922, 1.8, 0.56177276363491158, 0.14358599703992839]
properties:
  dtheta_plus: 0.72267964602704526
  step_length: 0.39999999999999997
  step_height: -0.10000000000000001
  step_duration: 1.2975416953923424
  speed: 0.30827525729649136
  max_abs_torque: 62.327306149279451
  min_normal_force_mg: 0.97291719923060693
  max_friction_ratio: 0.49999713075765967
  swing_clearance_mid: 0.13212097253518729
  cost_of_transport: 0.3985619443317035
  torque_cost: 2484.8891945576765
  zero_dynamics_eigenvalue: 0.49389548350290174
  impact_friction_ratio: 0.14955613897562683
  liftoff_velocity: 0.39344275194458195
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2484.89
  max_constraint_violation: 2.69566e-06
  feasible: true
  evaluations: 3451
  seconds: 0.838071
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -1.93641e-07
  constraint.eigenvalue: -0.406105
  constraint.phase_velocity: -0.047742
  constraint.torque_q31: -0.875418
  constraint.torque_q32: -0.979195
  constraint.torque_q41: -0.828015
  constraint.torque_q42: -0.9933
  constraint.normal_force: -0.773956
  constraint.friction+: -3.18534e-06
  constraint.friction-: -0.41786
  constraint.torso: -0.830977
  constraint.contact_pull: 2.69566e-06
  constraint.reach: -0.4
  constraint.clearance: -9.28313e-12
  constraint.corner_previous_front: -1.40135e-07
  constraint.corner_current_front: -2.25418
  constraint.clearance_mid: -1.64242
  constraint.swing_descent: -6.12183
  constraint.touchdown_forward: -2.65604e-12
  constraint.impact_friction+: -0.642411
  constraint.impact_friction-: -0.346589
  constraint.liftoff: -0.27366
  constraint.speed_min: -0.0275858
