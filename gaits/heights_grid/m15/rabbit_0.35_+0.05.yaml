format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27842261615877467
  theta_minus: 0.17699194002380653
bezier:
  degree: 5
  coefficients:
    q31: [-0.85749267265022422, -0.85965140751342295, -0.37251593184200654, 0.2285277994377633, -0.18565730609933853, -0.19355911342638915]
    q32: [-0.19355911342638915, -0.42187317473379282, -0.35190426693012739, -1.3498883054236142, -1.5, -0.85749267265022422]
    q41: [0.60808918910371135, 0.51135579245732632, 0, 0, 0, 0.19105118302120364]
    q42: [0.19105118302120364, 0.51046622481008697, 1.8, 1.7999999999999963, 1.8, 0.60808918910371135]
properties:
  dtheta_plus: 0.58192625413762233
  step_length: 0.34999999999999992
  step_height: 0.050000000000000003
  step_duration: 1.1419458806334402
  speed: 0.30649438466020307
  max_abs_torque: 53.441305443440761
  min_normal_force_mg: 0.82693156695386261
  max_friction_ratio: 0.36484269441384964
  swing_clearance_mid: 0.21576320633020268
  cost_of_transport: 0.4571874901786096
  torque_cost: 2444.5401362125722
  zero_dynamics_eigenvalue: 0.5830606227910663
  impact_friction_ratio: 0.086133209359196508
  liftoff_velocity: 0.33527913921727159
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2444.54
  max_constraint_violation: 2.8114e-06
  feasible: true
  evaluations: 1037
  seconds: 0.253783
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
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
  constraint.periodicity: -2.8114e-06
  constraint.eigenvalue: -0.316939
  constraint.phase_velocity: -0.629912
  constraint.torque_q31: -0.875128
  constraint.torque_q32: -0.950479
  constraint.torque_q41: -0.884763
  constraint.torque_q42: -0.961599
  constraint.normal_force: -0.62693
  constraint.friction+: -0.111765
  constraint.friction-: -0.486942
  constraint.torso: -0.467852
  constraint.reach: -0.4
  constraint.clearance: 1.65974e-10
  constraint.corner_current_back: -4.0868
  constraint.corner_target_near: -1.01867
  constraint.clearance_mid: -3.31526
  constraint.swing_descent: -17.4091
  constraint.impact_friction+: -0.583971
  constraint.impact_friction-: -0.41234
  constraint.liftoff: -0.369388
  constraint.speed_min: -0.0216674
