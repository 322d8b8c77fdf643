format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.081833467578557265
  theta_minus: 0.44584933267081212
bezier:
  degree: 5
  coefficients:
    q31: [-0.0022999781822452825, 0.18394559603232283, -0.00020957029467010924, 0.31704530318033669, 0.074073819956615355, -0.011696620598796503]
    q32: [-0.011696620598796503, -0.18979027429795106, -0.76620900064718955, -0.26699838939802595, -0.22628495443056471, -0.0022999781822452825]
    q41: [0.12572217020900561, -0.19496630816144195, 0, 0.33838066680498247, 0.87648507535821241, 1.1998810555408468]
    q42: [1.1998810555408468, 1.5918680665913065, 1.8, 1.8, 1.0400362654099142, 0.12572217020900561]
properties:
  dtheta_plus: 0.51487766155248638
  step_length: 0.34999999999999998
  step_height: -0.20000000000000001
  step_duration: 0.72615518442921823
  speed: 0.48199063713235268
  max_abs_torque: 27.217505569183238
  min_normal_force_mg: 0.19887722069733471
  max_friction_ratio: 0.22415223353953317
  swing_clearance_mid: 0.24477796114359937
  cost_of_transport: 0.40913196758451015
  torque_cost: 351.80769256694151
  zero_dynamics_eigenvalue: 0.20716221491493442
  impact_friction_ratio: 0.14008454374697699
  liftoff_velocity: 0.59794026946734213
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 351.807
  max_constraint_violation: 6.07942e-06
  feasible: true
  evaluations: 1173
  seconds: 0.304554
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: -2.3886e-06
  constraint.eigenvalue: -0.692838
  constraint.phase_velocity: -2.98507
  constraint.torque_q31: -0.993242
  constraint.torque_q32: -0.991757
  constraint.torque_q41: -0.98729
  constraint.torque_q42: -0.967076
  constraint.normal_force: 6.07942e-06
  constraint.friction+: -0.106315
  constraint.friction-: -0.0609148
  constraint.torso: -0.728899
  constraint.clearance: -1.0794e-06
  constraint.corner_previous_front: -0.18236
  constraint.corner_current_front: -3.27368
  constraint.clearance_mid: -3.89556
  constraint.swing_descent: -9.00201
  constraint.impact_friction+: -0.633895
  constraint.impact_friction-: -0.356435
  constraint.liftoff: -0.30035
  constraint.speed_min: -0.606638
