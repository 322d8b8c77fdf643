format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23975715072881876
  theta_minus: 0.55860626335214636
bezier:
  degree: 5
  coefficients:
    q31: [-0.11456839146834047, -0.49442505930839664, 0.29045030983165354, 0.38218479325736116, 0.23588331300459361, 0.17291217554018684]
    q32: [0.17291217554018684, -0.42897578689592114, -0.78330007659301615, -0.81839778107521177, -0.30924544045133179, -0.11456839146834047]
    q41: [0.089524163506285573, -0.116696846809777, 0.0002680604939444462, 0.53079995590088125, 0.90405229830231482, 1.1112898576511612]
    q42: [1.1112898576511612, 1.3090160128342916, 1.8, 1.6670458281341554, 0.53468213159720357, 0.089524163506285573]
properties:
  dtheta_plus: 0.47576283141400977
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 1.5651505574203326
  speed: 0.35140389363340563
  max_abs_torque: 101.6178532219098
  min_normal_force_mg: 1.1463682376671935
  max_friction_ratio: 0.4031538579888031
  swing_clearance_mid: 0.17201834121194676
  cost_of_transport: 0.5215495763152137
  torque_cost: 5541.5602559824829
  zero_dynamics_eigenvalue: 0.38162369950484942
  impact_friction_ratio: 0.19442440057326976
  liftoff_velocity: 0.35623756233947346
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5541.55
  max_constraint_violation: 3.13771e-06
  feasible: true
  evaluations: 1819
  seconds: 0.346181
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.60142e-06
  constraint.eigenvalue: -0.518376
  constraint.phase_velocity: -0.000169773
  constraint.torque_q31: -0.803474
  constraint.torque_q32: -0.985528
  constraint.torque_q41: -0.543909
  constraint.torque_q42: -0.997582
  constraint.normal_force: -0.946806
  constraint.friction+: -0.111481
  constraint.friction-: -0.512936
  constraint.torso: -0.541771
  constraint.contact_pull: 3.13771e-06
  constraint.reach: -0.4
  constraint.clearance: 5.70655e-13
  constraint.corner_previous_front: 5.07139e-11
  constraint.corner_current_front: -3.65226
  constraint.clearance_mid: -2.44037
  constraint.swing_descent: -6.49221
  constraint.touchdown_forward: 4.86e-13
  constraint.impact_friction+: -0.68166
  constraint.impact_friction-: -0.299959
  constraint.liftoff: -0.192716
  constraint.speed_min: -0.171381
