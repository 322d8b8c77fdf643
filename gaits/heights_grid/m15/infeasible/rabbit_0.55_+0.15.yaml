format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50172002650443304
  theta_minus: 0.26398639198772955
bezier:
  degree: 5
  coefficients:
    q31: [-1.3581921957036711, -2.0798079689891007, -0.43988201278523403, 0.35615903198804127, 0.15049744642996557, -0.12965687053119351]
    q32: [-0.12965687053119351, -0.68265669349442915, 1.4999999999902451, -0.52004698218386547, -1.4999999999899745, -1.3581921957036711]
    q41: [0.95981211482141848, 1.3621173398749564, 0, 0, 0, 0.034154301460788364]
    q42: [0.034154301460788364, 0.12331420064373794, 1.7999999999978651, 1.8, 1.8, 0.95981211482141848]
properties:
  dtheta_plus: 0.18591363446957354
  step_length: 0.55000000000000016
  step_height: 0.14999999999999999
  step_duration: 744011.55581437296
  speed: 7.3923583001071328e-07
  max_abs_torque: 62.050730864122244
  min_normal_force_mg: 0.97051173931328349
  max_friction_ratio: 0.32094458987877844
  swing_clearance_mid: 0.3641259753774293
  cost_of_transport: 0.64320869453840801
  torque_cost: 2597638471.9495244
  zero_dynamics_eigenvalue: 0.43649147116249326
  impact_friction_ratio: 0.18183376844798022
  liftoff_velocity: 0.026937198881304518
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.85171e+07
  max_constraint_violation: 1.44217
  feasible: false
  evaluations: 1600
  seconds: 0.330646
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -0.530062
  constraint.eigenvalue: -0.463509
  constraint.phase_velocity: 1.44217
  constraint.torque_q31: -0.127561
  constraint.torque_q32: -0.632203
  constraint.torque_q41: -0.179182
  constraint.torque_q42: -0.945856
  constraint.normal_force: -0.264482
  constraint.friction+: 0.000547766
  constraint.friction-: 0.000770883
  constraint.torso: 0.00211479
  constraint.reach: -0.4
  constraint.clearance: 0.109339
  constraint.corner_current_back: -4.55115
  constraint.corner_target_near: -0.235951
  constraint.clearance_mid: -6.28252
  constraint.swing_descent: -13.0592
  constraint.impact_friction+: -0.670834
  constraint.impact_friction-: -0.313033
  constraint.liftoff: -0.10432
  constraint.speed_min: 0.999974
