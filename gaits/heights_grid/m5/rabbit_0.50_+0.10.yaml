format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37369239168136298
  theta_minus: 0.30812693353368165
bezier:
  degree: 5
  coefficients:
    q31: [-1.1661266496700924, -1.8089300226446834, -0.77392902440727074, 0.6613957640574285, 0.28731629458518132, -0.092487972871671958]
    q32: [-0.092487972871671958, -0.75193102794972277, 0.61742221657930774, -1.4871370139273354, -1.5, -1.1661266496700924]
    q41: [0.96913348771428132, 1.2194387419471924, 7.8648332641541871e-21, 0, 0, 0.18549478454752968]
    q42: [0.18549478454752968, 0.46088607457378605, 1.8, 1.6861431626460568, 1.8, 0.96913348771428132]
properties:
  dtheta_plus: 0.58202262645166647
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.376635880742854
  speed: 0.36320424811983854
  max_abs_torque: 90.737398368364055
  min_normal_force_mg: 0.81161569729728544
  max_friction_ratio: 0.37514083257284125
  swing_clearance_mid: 0.22063879216765594
  cost_of_transport: 0.56285617005915767
  torque_cost: 4792.3981989249678
  zero_dynamics_eigenvalue: 0.45558287593488039
  impact_friction_ratio: 0.1198531067050214
  liftoff_velocity: 0.14295462879067034
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4792.4
  max_constraint_violation: 1.82729e-06
  feasible: true
  evaluations: 4996
  seconds: 0.80602
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -1.82729e-06
  constraint.eigenvalue: -0.444417
  constraint.phase_velocity: -1.40292
  constraint.torque_q31: -0.8501
  constraint.torque_q32: -0.85751
  constraint.torque_q41: -0.634076
  constraint.torque_q42: -0.978879
  constraint.normal_force: -0.611615
  constraint.friction+: -0.258781
  constraint.friction-: -0.186643
  constraint.torso: 3.71125e-12
  constraint.reach: -7.54952e-13
  constraint.clearance: -1.01558e-12
  constraint.corner_current_back: -4.10247
  constraint.corner_target_near: -3.17958
  constraint.clearance_mid: -3.41278
  constraint.swing_descent: -18.9442
  constraint.impact_friction+: -0.377446
  constraint.impact_friction-: -0.615448
  constraint.liftoff: -0.180272
  constraint.speed_min: -0.210723
