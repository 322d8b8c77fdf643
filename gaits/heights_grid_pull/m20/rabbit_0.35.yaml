format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22067724425182819
  theta_minus: 0.22174478629509092
bezier:
  degree: 5
  coefficients:
    q31: [-0.35909365022980505, -0.20815000371168715, -0.013115211185994811, 0.08467266015588977, 0.017524368920111243, 0.086414183949069912]
    q32: [0.086414183949069912, 0.066265457035155517, -0.21032529728979885, -0.70722652817350029, -0.66349919062405316, -0.35909365022980505]
    q41: [0.15837639316978475, 0.056677997357361079, 0, 0, 0, 0.15220478590587302]
    q42: [0.15220478590587302, 0.37339203598715787, 1.7999999999999921, 0.62491277883410656, 0.47419750705653257, 0.15837639316978475]
properties:
  dtheta_plus: 0.76739925402598985
  step_length: 0.34999999999999987
  step_duration: 1.1607236158990979
  speed: 0.30153603769738885
  max_abs_torque: 28.47525703177098
  min_normal_force_mg: 0.9287634079986784
  max_friction_ratio: 0.38945006224445355
  swing_clearance_mid: 0.081288731083150101
  cost_of_transport: 0.14153802220061887
  torque_cost: 508.21179886136946
  zero_dynamics_eigenvalue: 0.71835640998509886
  impact_friction_ratio: 0.14588233131666037
  liftoff_velocity: 0.33804938569110476
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 508.213
  max_constraint_violation: 8.43485e-06
  feasible: true
  evaluations: 494
  seconds: 0.123415
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 2.90608e-06
  constraint.eigenvalue: -0.181644
  constraint.phase_velocity: 8.43485e-06
  constraint.torque_q31: -0.963963
  constraint.torque_q32: -0.98256
  constraint.torque_q41: -0.99156
  constraint.torque_q42: -0.988535
  constraint.normal_force: -0.728768
  constraint.friction+: -0.102677
  constraint.friction-: -0.484048
  constraint.torso: -0.883184
  constraint.contact_pull: 3.1292e-06
  constraint.reach: -0.4
  constraint.clearance: 4.23097e-07
  constraint.clearance_mid: -0.625775
  constraint.swing_descent: -4.14195
  constraint.touchdown_forward: 2.62659e-06
  constraint.impact_friction+: -0.639117
  constraint.impact_friction-: -0.350409
  constraint.liftoff: -0.322982
  constraint.speed_min: -0.00508936
