format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12223897754169129
  theta_minus: 0.2669119058420259
bezier:
  degree: 5
  coefficients:
    q31: [-0.13419383595728018, 0.06060185257483211, 0.10979341717224715, 0.10681953699912035, 0.11282433866616134, 0.053972758246750796]
    q32: [0.053972758246750796, -0.071322624906544313, -0.43259692966592567, -0.717494611800086, -0.36579818345802928, -0.13419383595728018]
    q41: [0.15891529720524528, -0.047768487775965679, 1.5471718526089838e-18, 2.5471008642875858e-18, 0.24680250242444868, 0.56088387556461783]
    q42: [0.56088387556461783, 0.96255633326324719, 1.8, 1.6508333907952972, 0.80704376767797326, 0.15891529720524528]
properties:
  dtheta_plus: 0.77234320996658123
  step_length: 0.29999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.56316714035397974
  speed: 0.53270153477249116
  max_abs_torque: 11.54212075854111
  min_normal_force_mg: 0.19999575382549206
  max_friction_ratio: 0.38186814219137671
  swing_clearance_mid: 0.19375186061145763
  cost_of_transport: 0.12070387485204322
  torque_cost: 48.226579710318248
  zero_dynamics_eigenvalue: 0.45908187044923188
  impact_friction_ratio: 0.23043839025843899
  liftoff_velocity: 0.68998725637299607
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 48.2263
  max_constraint_violation: 7.22694e-06
  feasible: true
  evaluations: 1224
  seconds: 0.195957
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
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
  constraint.periodicity: -6.40685e-06
  constraint.eigenvalue: -0.440918
  constraint.phase_velocity: -5.77665
  constraint.torque_q31: -0.999243
  constraint.torque_q32: -0.994079
  constraint.torque_q41: -0.999409
  constraint.torque_q42: -0.998026
  constraint.normal_force: 7.22694e-06
  constraint.friction+: -0.0236252
  constraint.friction-: -0.176368
  constraint.torso: -0.87951
  constraint.reach: -0.4
  constraint.clearance: -3.90006e-07
  constraint.corner_previous_front: -0.602808
  constraint.corner_current_front: -2.413
  constraint.clearance_mid: -2.87504
  constraint.swing_descent: -6.55182
  constraint.impact_friction+: -0.711784
  constraint.impact_friction-: -0.262677
  constraint.liftoff: -0.528872
  constraint.speed_min: -0.775685
