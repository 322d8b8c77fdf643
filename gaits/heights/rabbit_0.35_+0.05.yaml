format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27001782260607671
  theta_minus: 0.18587260228636943
bezier:
  degree: 5
  coefficients:
    q31: [-0.94288169404900013, -0.86923396511894513, -0.49850974084917704, 0.15210626951281658, -0.25562372735850841, -0.26460613569337199]
    q32: [-0.26460613569337199, -0.42626845621937626, -0.76559203819349986, -1.1050952695686183, -1.4999970037401471, -0.94288169404900013]
    q41: [0.63271470892493176, 0.48567524898378156, 1.7480516785930881e-19, 0, 4.2772375613884017e-19, 0.18794444199856766]
    q42: [0.18794444199856766, 0.46568604837210226, 1.8, 1.8, 1.8, 0.63271470892493176]
properties:
  dtheta_plus: 0.70422843640475519
  step_length: 0.34999999999999987
  step_height: 0.050000000000000003
  step_duration: 0.98814872761599493
  speed: 0.35419769334157719
  max_abs_torque: 41.600524589124227
  min_normal_force_mg: 0.40380046534307351
  max_friction_ratio: 0.60002016380759871
  swing_clearance_mid: 0.21516296725399048
  cost_of_transport: 0.34663760068039728
  torque_cost: 995.35186695590824
  zero_dynamics_eigenvalue: 0.50492373224392784
  impact_friction_ratio: 0.14705972768289938
  liftoff_velocity: 0.43575989806219256
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 995.352
  max_constraint_violation: 7.88944e-06
  feasible: true
  evaluations: 903
  seconds: 0.188012
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 7.3729e-07
  constraint.eigenvalue: -0.395076
  constraint.phase_velocity: -1.71829
  constraint.torque_q31: -0.948564
  constraint.torque_q32: -0.923084
  constraint.torque_q41: -0.955297
  constraint.torque_q42: -0.954297
  constraint.normal_force: -0.203801
  constraint.friction+: 7.88944e-06
  constraint.friction-: -0.465816
  constraint.clearance: 7.86152e-07
  constraint.corner_current_back: -4.15388
  constraint.corner_target_near: -0.282634
  constraint.clearance_mid: -3.30326
  constraint.swing_descent: -16.1341
  constraint.impact_friction+: -0.73911
  constraint.impact_friction-: -0.448121
  constraint.liftoff: -0.436414
