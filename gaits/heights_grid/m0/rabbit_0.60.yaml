format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37257961171715959
  theta_minus: 0.40272676694122356
bezier:
  degree: 5
  coefficients:
    q31: [-1.0664950097611579, -1.1674257990232573, -0.64681534644485017, 0.047121507551083429, -0.44981803995136377, -0.18553710435527676]
    q32: [-0.18553710435527676, -0.071486303229349624, -0.25067288132816778, -0.4809841020578926, -1.3632294292041522, -1.0664950097611579]
    q41: [0.33743013568896674, 0.61472535901810399, 0, 0, 0.29785789231920162, 0.12612708219397092]
    q42: [0.12612708219397092, -0.074991241082728116, 1.1318657159608498, 1.1942631244998054, 1.1406994428011952, 0.33743013568896674]
properties:
  dtheta_plus: 1.1219184109224818
  step_length: 0.60000000000000009
  step_duration: 0.99898025320142203
  speed: 0.60061247264616702
  max_abs_torque: 51.794357489898672
  min_normal_force_mg: 0.45947408950017377
  max_friction_ratio: 0.49999809207522022
  swing_clearance_mid: 0.12916572803993426
  cost_of_transport: 0.15284259705000078
  torque_cost: 635.77987864519071
  zero_dynamics_eigenvalue: 0.48768520442562363
  impact_friction_ratio: 0.4999997396277705
  liftoff_velocity: 0.45904396308795348
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 635.775
  max_constraint_violation: 6.79927e-06
  feasible: true
  evaluations: 2142
  seconds: 0.333824
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -6.79927e-06
  constraint.eigenvalue: -0.412315
  constraint.phase_velocity: -5.36925
  constraint.torque_q31: -0.929514
  constraint.torque_q32: -0.880769
  constraint.torque_q41: -0.991678
  constraint.torque_q42: -0.99241
  constraint.normal_force: -0.259472
  constraint.friction+: -8.00385e-07
  constraint.friction-: -0.21601
  constraint.torso: -0.0548096
  constraint.reach: -0.4
  constraint.clearance: -0.051903
  constraint.clearance_mid: -1.58331
  constraint.swing_descent: -2.73856
  constraint.impact_friction+: -0.894427
  constraint.impact_friction-: -2.32884e-07
  constraint.liftoff: -0.250386
  constraint.speed_min: -1.0021
