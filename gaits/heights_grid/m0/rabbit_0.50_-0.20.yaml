format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10449489831236501
  theta_minus: 0.61264936518357693
bezier:
  degree: 5
  coefficients:
    q31: [-0.0046059269075072184, 0.21974039927956601, 0.22530441708670879, 0.41020658145383732, 0.33579372668151447, 0.3565286340188053]
    q32: [0.3565286340188053, 0.31351641129328228, -0.26442411436345448, -0.296933185584071, -0.26430658678088542, -0.0046059269075072184]
    q41: [0.16167124980070835, -0.047054007499706313, 0, 0.29005323078043693, 0.64448449130124497, 0.87369065493996712]
    q42: [0.87369065493996712, 1.1166136217346221, 1.8, 1.8, 1.1572088265202207, 0.16167124980070835]
properties:
  dtheta_plus: 1.0368116983147895
  step_length: 0.49999999999999983
  step_height: -0.20000000000000001
  step_duration: 0.58424882046853688
  speed: 0.85579975942275088
  max_abs_torque: 32.622226718918974
  min_normal_force_mg: 0.19915082831833963
  max_friction_ratio: 0.30948431442473751
  swing_clearance_mid: 0.24559660552812737
  cost_of_transport: 0.2407907976668755
  torque_cost: 194.27240311391006
  zero_dynamics_eigenvalue: 0.26323880395302723
  impact_friction_ratio: 0.22323602501711817
  liftoff_velocity: 0.68485408554791727
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 194.272
  max_constraint_violation: 7.3115e-06
  feasible: true
  evaluations: 546
  seconds: 0.134278
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -7.3115e-06
  constraint.eigenvalue: -0.636761
  constraint.phase_velocity: -16.6826
  constraint.torque_q31: -0.99541
  constraint.torque_q32: -0.992204
  constraint.torque_q41: -0.992663
  constraint.torque_q42: -0.952702
  constraint.normal_force: 7.25272e-06
  constraint.friction+: -0.06027
  constraint.friction-: -0.106417
  constraint.torso: -0.687846
  constraint.clearance: -1.323e-07
  constraint.corner_previous_front: -0.0474904
  constraint.corner_current_front: -3.57728
  constraint.clearance_mid: -3.91193
  constraint.swing_descent: -6.27691
  constraint.impact_friction+: -0.705862
  constraint.impact_friction-: -0.270115
  constraint.liftoff: -0.256946
  constraint.speed_min: -1.85268
