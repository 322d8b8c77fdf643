format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.61107168185709648
  theta_minus: 0.24905263401695982
bezier:
  degree: 5
  coefficients:
    q31: [-1.3327660671946513, -2.3048701123018955, -0.88503209686828443, 0.2249610095130134, 0.16445781928005132, 0.0034326979423495996]
    q32: [0.0034326979423495996, -0.39250515874015313, 0.76370385498371562, -0.36524581869566641, -1.4999999982321532, -1.3327660671946513]
    q41: [0.99946211337525315, 1.5076758222254427, 0, 0, 0.50054538060274278, 0.047313214849363676]
    q42: [0.047313214849363676, -0.55323865462966415, 1.8, 0.85499694603648246, 1.279034341389605, 0.99946211337525315]
properties:
  dtheta_plus: 0
  step_length: 0.60000000000000009
  step_height: 0.20000000000000001
  step_duration: 860124.3158740527
  speed: 6.9757358201213511e-07
  max_abs_torque: 71.081330344638133
  min_normal_force_mg: 0.96883901397470484
  max_friction_ratio: 0.39448983565756091
  swing_clearance_mid: 0.15607895475778094
  cost_of_transport: 0.75187486951859739
  torque_cost: 4204884997.6023908
  zero_dynamics_eigenvalue: 0.42761802153772155
  impact_friction_ratio: 0.068280439451491204
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.62436e+07
  max_constraint_violation: 1.83141
  feasible: false
  evaluations: 2403
  seconds: 0.418723
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.751564
  constraint.eigenvalue: -0.472382
  constraint.phase_velocity: 1.83141
  constraint.torque_q31: 0.00327045
  constraint.torque_q32: -0.759713
  constraint.torque_q41: -0.287762
  constraint.torque_q42: -0.955789
  constraint.normal_force: -0.519815
  constraint.friction+: -0.129849
  constraint.friction-: 0.192353
  constraint.torso: 0.0604975
  constraint.reach: -6.09441e-09
  constraint.clearance: 0.203086
  constraint.corner_current_back: -1.81884
  constraint.corner_target_near: -1.30131
  constraint.clearance_mid: -2.12158
  constraint.swing_descent: -17.0308
  constraint.impact_friction+: -0.430717
  constraint.impact_friction-: -0.56696
  constraint.liftoff: -0.0909059
  constraint.speed_min: 0.999978
