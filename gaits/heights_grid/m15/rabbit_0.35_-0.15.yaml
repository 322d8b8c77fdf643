format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.092741508262945915
  theta_minus: 0.40423870509175419
bezier:
  degree: 5
  coefficients:
    q31: [-0.051535771672336306, 0.15617894452387399, -0.080343188770146678, 0.18715918132402443, 0.057290861267633331, 0.0022639479597332535]
    q32: [0.0022639479597332535, -0.12883946906748786, -0.88838272866591517, -0.52395815107410726, -0.30964066696306841, -0.051535771672336306]
    q41: [0.11496921552358008, -0.13425958822364703, 0, 0.23567532691157425, 0.68668008524223167, 1.0013302029688411]
    q42: [1.0013302029688411, 1.3874305695909539, 1.8, 1.8, 0.96234857950954444, 0.11496921552358008]
properties:
  dtheta_plus: 0.66187224490724694
  step_length: 0.35000000000000003
  step_height: -0.14999999999999999
  step_duration: 0.63965317143310929
  speed: 0.54717152299244209
  max_abs_torque: 16.261909274488929
  min_normal_force_mg: 0.19944188283299522
  max_friction_ratio: 0.22708953276304183
  swing_clearance_mid: 0.22593489273070513
  cost_of_transport: 0.31843050898697145
  torque_cost: 227.82574193795631
  zero_dynamics_eigenvalue: 0.27276375361743099
  impact_friction_ratio: 0.14478791710674074
  liftoff_velocity: 0.68460680063313506
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 227.826
  max_constraint_violation: 2.51918e-06
  feasible: true
  evaluations: 1089
  seconds: 0.280901
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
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
  constraint.periodicity: 2.91121e-07
  constraint.eigenvalue: -0.627236
  constraint.phase_velocity: -4.43572
  constraint.torque_q31: -0.996657
  constraint.torque_q32: -0.99119
  constraint.torque_q41: -0.99243
  constraint.torque_q42: -0.988247
  constraint.normal_force: 2.51918e-06
  constraint.friction+: -0.0902339
  constraint.friction-: -0.0914766
  constraint.torso: -0.835516
  constraint.clearance: -1.04017e-09
  constraint.corner_previous_front: -0.129451
  constraint.corner_current_front: -3.46994
  constraint.clearance_mid: -3.5187
  constraint.swing_descent: -8.04559
  constraint.impact_friction+: -0.638134
  constraint.impact_friction-: -0.351546
  constraint.liftoff: -0.366466
  constraint.speed_min: -0.823905
