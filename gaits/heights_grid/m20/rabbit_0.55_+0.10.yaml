format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42258312969201928
  theta_minus: 0.32407742773171944
bezier:
  degree: 5
  coefficients:
    q31: [-1.2776684431144234, -1.7708692009521174, -0.6447308388507822, 0.11405799533374227, -0.23471883440275296, -0.13374402784713979]
    q32: [-0.13374402784713979, -0.15644955543088523, 1.3826936818397737, -1.4203307070570199, -1.5, -1.2776684431144234]
    q41: [0.89775124817215912, 1.2210642400666623, 0, 0, 0.60830562714219394, 0.10322353248506951]
    q42: [0.10322353248506951, -0.5155256063808964, 1.8, 0.54385372204190141, 1.8, 0.89775124817215912]
properties:
  dtheta_plus: 0.72319476279854955
  step_length: 0.54999999999999993
  step_height: 0.10000000000000001
  step_duration: 1.3352208697222128
  speed: 0.41191686894051111
  max_abs_torque: 124.38848339670554
  min_normal_force_mg: 1.0850378327447538
  max_friction_ratio: 0.40158478265873915
  swing_clearance_mid: 0.16132148979882954
  cost_of_transport: 0.63112058792780579
  torque_cost: 8630.6317595156997
  zero_dynamics_eigenvalue: 0.51556594137828748
  impact_friction_ratio: 0.19150702740797659
  liftoff_velocity: 0.090602946646011734
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8630.63
  max_constraint_violation: 1.35713e-06
  feasible: true
  evaluations: 4499
  seconds: 0.831999
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.35713e-06
  constraint.eigenvalue: -0.384434
  constraint.phase_velocity: -1.35606
  constraint.torque_q31: -0.638306
  constraint.torque_q32: -0.693454
  constraint.torque_q41: -0.312331
  constraint.torque_q42: -0.942959
  constraint.normal_force: -0.885037
  constraint.friction+: -0.241178
  constraint.friction-: -0.226375
  constraint.torso: -9.9809e-13
  constraint.reach: -0.4
  constraint.clearance: -7.69107e-13
  constraint.corner_current_back: -1.89544
  constraint.corner_target_near: -0.471072
  constraint.clearance_mid: -2.22643
  constraint.swing_descent: -11.8748
  constraint.impact_friction+: -0.679165
  constraint.impact_friction-: -0.302987
  constraint.liftoff: -0.0970783
  constraint.speed_min: -0.373077
