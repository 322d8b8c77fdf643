format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38514248073005397
  theta_minus: 0.11764017796253248
bezier:
  degree: 5
  coefficients:
    q31: [-0.94592988544830536, -1.5413651864903262, 0.3523678612090953, -0.091806325441895043, 0.45121508952750183, -0.057413720549776226]
    q32: [-0.057413720549776226, -0.75867827158883949, 1.4999999999995419, -0.9057354472129574, -1.4999999999997111, -0.94592988544830536]
    q41: [1.086689206890757, 1.2644369145439727, 0, 0, 0, 0.31522219447887173]
    q42: [0.31522219447887173, 0.69921710135668214, 1.8, 1.8, 1.8, 1.086689206890757]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999998
  step_height: 0.14999999999999999
  step_duration: 502782.65869258827
  speed: 6.9612583876723801e-07
  max_abs_torque: 82.854627106728387
  min_normal_force_mg: 0.71998885769569754
  max_friction_ratio: 0.27945325906239532
  swing_clearance_mid: 0.2740406447764111
  cost_of_transport: 0.96941172026186295
  torque_cost: 3102164258.8872256
  zero_dynamics_eigenvalue: 0.57184245410883949
  impact_friction_ratio: 0.32740819433988005
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.85876e+09
  max_constraint_violation: 28.6779
  feasible: false
  evaluations: 1540
  seconds: 0.310262
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -1.22359
  constraint.eigenvalue: -0.328158
  constraint.phase_velocity: 28.6779
  constraint.torque_q31: -0.910935
  constraint.torque_q32: -0.957242
  constraint.torque_q41: -0.448716
  constraint.torque_q42: -0.991844
  constraint.normal_force: -0.519989
  constraint.friction+: -0.466321
  constraint.friction-: -0.212172
  constraint.torso: -0.658812
  constraint.clearance: 0.165768
  constraint.corner_current_back: -4.75006
  constraint.corner_target_near: -2.35124
  constraint.clearance_mid: -4.48081
  constraint.swing_descent: -32.0809
  constraint.impact_friction+: -0.164024
  constraint.impact_friction-: -0.786335
  constraint.liftoff: -0.19804
  constraint.speed_min: 0.999997
