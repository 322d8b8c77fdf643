format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29873534218880438
  theta_minus: 0.47447532321676084
bezier:
  degree: 5
  coefficients:
    q31: [-0.48950593738590154, -0.39275432343539024, -0.021560097395838317, 0.052916412359362355, 0.15142734948852496, 0.36034701433223904]
    q32: [0.36034701433223904, 0.28750260094847147, 0.33766525093191851, -0.87272625574879326, -0.89077963747436628, -0.48950593738590154]
    q41: [0.17697844181590083, 0.11091225991809936, 3.0672412580850549e-17, 0, 1.0890080111359299e-16, 0.023693869190750144]
    q42: [0.023693869190750144, 0.22561190906040796, 0.90945040364548835, 1.8, 1.220509312328933, 0.17697844181590083]
properties:
  dtheta_plus: 1.039404571862719
  step_length: 0.59999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.95803931234443096
  speed: 0.62627910177478197
  max_abs_torque: 21.854765074064325
  min_normal_force_mg: 0.5936054149050074
  max_friction_ratio: 0.50000950476555961
  swing_clearance_mid: 0.15993893609743012
  cost_of_transport: 0.14249222006630202
  torque_cost: 228.62415201457117
  zero_dynamics_eigenvalue: 0.45886806243557665
  impact_friction_ratio: 0.42003065067601997
  liftoff_velocity: 0.55690552786782532
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 228.624
  max_constraint_violation: 5.64236e-06
  feasible: true
  evaluations: 649
  seconds: 0.152342
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: -1.18135e-07
  constraint.eigenvalue: -0.441132
  constraint.phase_velocity: -5.47537
  constraint.torque_q31: -0.978772
  constraint.torque_q32: -0.991711
  constraint.torque_q41: -0.999134
  constraint.torque_q42: -0.988648
  constraint.normal_force: -0.393605
  constraint.friction+: 5.64236e-06
  constraint.friction-: -0.348934
  constraint.torso: -0.785997
  constraint.clearance: 1.20579e-06
  constraint.corner_previous_front: -0.671006
  constraint.corner_current_front: -2.27854
  constraint.clearance_mid: -2.19878
  constraint.swing_descent: -2.11073
  constraint.impact_friction+: -0.848243
  constraint.impact_friction-: -0.0737295
  constraint.liftoff: -0.281643
  constraint.speed_min: -1.0876
