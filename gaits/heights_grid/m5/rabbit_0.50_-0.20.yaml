format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11241629375702331
  theta_minus: 0.60563754533185987
bezier:
  degree: 5
  coefficients:
    q31: [-0.055011014755343701, 0.17758751812365492, 0.092099227293112901, 0.33894210460155638, 0.26469770086865346, 0.28829580359186785]
    q32: [0.28829580359186785, 0.21971688437435277, -0.49349881232749793, -0.38749225642924368, -0.34433104425194616, -0.055011014755343701]
    q41: [0.14639038564988643, -0.095565635847220276, 7.7355680954693004e-17, 0.27804384669299392, 0.65461055244217381, 0.89588442713322969]
    q42: [0.89588442713322969, 1.1736780679064691, 1.8, 1.8, 1.1830358331292385, 0.14639038564988643]
properties:
  dtheta_plus: 0.96462913556239271
  step_length: 0.5
  step_height: -0.20000000000000001
  step_duration: 0.61576980618420041
  speed: 0.81199174590647405
  max_abs_torque: 35.210492537571866
  min_normal_force_mg: 0.19907727891947199
  max_friction_ratio: 0.30872843864771171
  swing_clearance_mid: 0.24074281468361128
  cost_of_transport: 0.26348668422844457
  torque_cost: 214.46558142221301
  zero_dynamics_eigenvalue: 0.25299347447026832
  impact_friction_ratio: 0.20705925454937982
  liftoff_velocity: 0.6814386063404555
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 214.465
  max_constraint_violation: 8.72307e-06
  feasible: true
  evaluations: 631
  seconds: 0.102952
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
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
  constraint.periodicity: -8.26451e-06
  constraint.eigenvalue: -0.647007
  constraint.phase_velocity: -13.5067
  constraint.torque_q31: -0.99487
  constraint.torque_q32: -0.989893
  constraint.torque_q41: -0.991665
  constraint.torque_q42: -0.944899
  constraint.normal_force: 8.72307e-06
  constraint.friction+: -0.0755089
  constraint.friction-: -0.102412
  constraint.torso: -0.781777
  constraint.reach: -0.4
  constraint.clearance: -1.2198e-07
  constraint.corner_previous_front: -0.031593
  constraint.corner_current_front: -3.74735
  constraint.clearance_mid: -3.81486
  constraint.swing_descent: -6.16497
  constraint.impact_friction+: -0.692373
  constraint.impact_friction-: -0.286856
  constraint.liftoff: -0.256998
  constraint.speed_min: -1.70665
